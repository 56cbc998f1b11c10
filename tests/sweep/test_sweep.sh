#!/usr/bin/env bash
# tools/sweep/sweep end to end (issue 16, item 5): a 2 x 2 trimmed sweep
# (mu 0.2, 0.3 x thrust 3000, 3652 N, moment trim, shaft 0), then
#  - the table: 4 rows, one per grid point, every number finite, the trims
#    converged (TRIM.md: the moment trim converges at every mu 0..0.35 from
#    scenario b's controls in 44-75 revolutions; 70 are run), the window of
#    each row the revolution host_sim's trim printed as its last; the plots
#    are PNG files;
#  - resumability: the same command again runs nothing; with one result
#    deleted and another cut short (its end line gone, as an interrupted
#    write leaves it) it runs exactly those two, and the table comes out
#    byte for byte as before (host_sim is deterministic); a different
#    host_sim build makes every result stale;
#  - the remote path: one point through parallel's --sshlogin with a
#    stand-in ssh that runs the command in an empty environment (env -i,
#    from /), as a login on another machine would: its record comes back
#    over stdout and is filed here.
# host_sim invocations are counted by a wrapper given as --host-sim.
set -u
B=${RTROTOR_BUILD:-build}
S=tools/sweep/sweep
T=$(mktemp -d "${TMPDIR:-/tmp}/test_sweep.XXXXXX")
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

real=$(cd "$B" && pwd)/host_sim
[ -x "$real" ] || fail "no $real"
cat >"$T/host_sim" <<EOF
#!/bin/sh
echo run >>"$T/count"
exec "$real" "\$@"
EOF
chmod +x "$T/host_sim"
runs() { if [ -f "$T/count" ]; then wc -l <"$T/count"; else echo 0; fi; }
reset() { rm -f "$T/count"; }

GRID=(--mu 0.2,0.3 --thrust 3000,3652 --shaft 0 --trim moments --revs 70)
sweep() { "$S" "${GRID[@]}" --out "$T/out" --jobs 2 --host-sim "$T/host_sim" "$@" 2>"$T/err"; }

# --- the sweep -----------------------------------------------------------
sweep || { cat "$T/err"; fail "sweep exit status $?"; }
[ "$(runs)" -eq 4 ] || fail "4 points, $(runs) host_sim runs"
csv="$T/out/sweep.csv"
[ "$(wc -l <"$csv")" -eq 5 ] || fail "sweep.csv: $(wc -l <"$csv") lines, expected header + 4"
awk -F, '
    NR == 1 { n = NF; for (i = 1; i <= NF; i++) h[i] = $i; next }
    {
        # the last column (the trim message) is quoted text and may hold commas
        if (NF < n) { printf "FAIL: row %d: %d fields\n", NR - 1, NF; bad = 1 }
        for (i = 1; i < n; i++) {
            if (h[i] ~ /^(point_id|scenario|build|trim|trim_state|host|fx_target_N)$/) continue
            if ($i !~ /^-?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][-+]?[0-9]+)?$/) {
                printf "FAIL: row %d: %s = \"%s\" is not a finite number\n", NR - 1, h[i], $i; bad = 1
            }
            v[h[i]] = $i
        }
        if ($(col("trim_state")) != "converged") { printf "FAIL: row %d: trim %s\n", NR - 1, $(col("trim_state")); bad = 1 }
        pt[v["mu"] "/" v["thrust_target_N"]]++
    }
    function col(name,   i) { for (i = 1; i <= n; i++) if (h[i] == name) return i }
    END {
        split("0.2/3000 0.3/3000 0.2/3652 0.3/3652", want, " ")
        for (i in want) if (pt[want[i]] != 1) { printf "FAIL: point %s: %d rows\n", want[i], pt[want[i]]; bad = 1 }
        exit bad
    }' "$csv" || exit 1
# each row's window is the one host_sim's trim called its last revolution (in the record's log)
for f in "$T"/out/points/*.res; do
    w=$(sed -n 's/^#log trim: last revolution (steps \([0-9]*\)\.\.\([0-9]*\)).*/\1,\2/p' "$f")
    hdr=$(sed -n 's/^#header //p' "$f")
    val=$(sed -n 's/^#values //p' "$f")
    got=$(printf '%s\n%s\n' "$hdr" "$val" | awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
        { print $c["rev_first_step"] "," $c["rev_last_step"] }')
    [ -n "$w" ] && [ "$w" = "$got" ] || fail "$(basename "$f"): window $got, host_sim's last revolution $w"
done
for p in power controls hub_4rev; do
    head -c 8 "$T/out/$p.png" 2>/dev/null | od -An -tx1 | grep -q "89 50 4e 47" || fail "no PNG $p.png"
done
cp "$csv" "$T/first.csv"
echo "test_sweep: 4 points, 4 host_sim runs, 4 finite converged rows, plots written"

# --- resumable -----------------------------------------------------------
reset
sweep || { cat "$T/err"; fail "rerun exit status"; }
[ "$(runs)" -eq 0 ] || fail "a rerun with every result present ran host_sim $(runs) times"
set -- "$T"/out/points/*.res
rm "$1"
sed -i '$d' "$3"
reset
sweep || { cat "$T/err"; fail "resume exit status"; }
[ "$(runs)" -eq 2 ] || fail "one result deleted, one cut short: $(runs) host_sim runs, expected 2"
grep -q "2 done, 2 to run" "$T/err" || fail "the resume did not say 2 done, 2 to run: $(head -1 "$T/err")"
cmp -s "$csv" "$T/first.csv" || fail "the resumed table differs from the first"
echo "# a rebuilt host_sim" >>"$T/host_sim"
reset
sweep --dry-run >"$T/dry" || fail "dry run exit status"
[ "$(grep -c "another host_sim build" "$T/dry")" -eq 4 ] || fail "a changed host_sim did not make the 4 results stale"
[ "$(runs)" -eq 0 ] || fail "--dry-run ran host_sim"
echo "test_sweep: resumable (0 runs when complete, 2 for one deleted and one cut-short result; same table)"

# --- remote: through --sshlogin with a stand-in ssh ----------------------
cat >"$T/ssh" <<EOF
#!/bin/bash
# ssh [options] host [--] command...: run command from / in a login-like environment
echo "\$@" >>"$T/ssh.calls"
while [ \$# -gt 0 ]; do case "\$1" in -*) shift ;; *) break ;; esac; done
shift
[ "\${1:-}" = -- ] && shift
cd /
exec env -i HOME="\$HOME" PATH=/usr/bin:/bin SHELL=/bin/bash bash -c "\$*"
EOF
chmod +x "$T/ssh"
reset
"$S" --mu 0.25 --collective 7 --revs 5 --out "$T/remote" --host-sim "$T/host_sim" \
    --sshlogin "1/$T/ssh node1" 2>"$T/err" || { cat "$T/err"; fail "remote sweep exit status"; }
[ "$(runs)" -eq 1 ] || fail "remote: $(runs) host_sim runs"
[ -s "$T/ssh.calls" ] || fail "remote: the stand-in ssh was not used"
awk -F'\t' 'NR == 2 && $2 !~ /ssh node1$/ { exit 1 }' "$T/remote/joblog" || fail "remote: the joblog names no sshlogin"
[ "$(wc -l <"$T/remote/sweep.csv")" -eq 2 ] || fail "remote: no row in the table"
echo "test_sweep: a point run through --sshlogin (stand-in ssh, empty environment) filed"
echo "test_sweep: ok"
