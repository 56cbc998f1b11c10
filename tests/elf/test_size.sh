#!/usr/bin/env bash
# make size (tools/fw_size.sh) on the built image (issue 14, defect 6): text,
# data and bss in hex and decimal, flash and RAM in bytes and as % of the
# board's memory, no debug sections. Checked against an independent reading
# of the same ELF: the section headers (readelf -S: allocated sections;
# NOBITS = bss, writable = data, the rest = text) and the MEMORY regions of
# linker/<board>.ld (LENGTH with its K/M suffix). Exact: the same bytes
# counted two ways, percentages to the two decimals printed.
set -u
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
BOARD=${RTROTOR_BOARD:-mps2-an386}
ELF=${RTROTOR_ELF:-$ROOT/build/arm/$BOARD/rtrotor.elf}
fail() { echo "FAIL [$BOARD]: $*"; exit 1; }

out=$("$ROOT/tools/fw_size.sh" "$ELF" "$BOARD") || fail "fw_size.sh failed"
printf '%s\n' "$out"
printf '%s\n' "$out" | grep -qi 'debug_\|\.comment\|ARM\.attributes' && fail "debug or other unloaded sections listed"

# independent: section headers
read -r text data bss < <(arm-none-eabi-readelf -SW "$ELF" | awk '
  /^ *\[ *[0-9]+\]/ {
    sub(/^ *\[ *[0-9]+\] */, "")
    name = $1; type = $2; size = strtonum("0x" $5); flg = $7
    if ($7 ~ /^[0-9]+$/) flg = ""        # no flags: the column is Lk
    if (flg !~ /A/) next
    if (type == "NOBITS") b += size; else if (flg ~ /W/) d += size; else t += size
  }
  function strtonum(s,   n, i) { n = 0; s = tolower(s); sub(/^0x/, "", s)
    for (i = 1; i <= length(s); i++) n = n * 16 + index("0123456789abcdef", substr(s, i, 1)) - 1
    return n }
  END { print t + 0, d + 0, b + 0 }')
# independent: linker/<board>.ld
len() { sed -n "s/^ *$1 *([a-z]*) *: *ORIGIN *= *[0-9a-fA-Fx]*, *LENGTH *= *\([0-9]*\)\([KM]\?\).*/\1 \2/p" \
          "$ROOT/linker/$BOARD.ld" | awk '{ print $1 * ($2 == "M" ? 1048576 : $2 == "K" ? 1024 : 1) }'; }
flash_len=$(len FLASH); ram_len=$(len RAM)
[ -n "$flash_len" ] && [ -n "$ram_len" ] || fail "no MEMORY regions in linker/$BOARD.ld"

check() {  # row name, bytes, [region length]
  local line hex dec
  line=$(printf '%s\n' "$out" | awk -v r="$1" '$1 == r')
  [ -n "$line" ] || fail "no '$1' line"
  hex=$(echo "$line" | awk '{ print $2 }'); dec=$(echo "$line" | awk '{ print $3 }')
  [ "$dec" = "$2" ] || fail "$1: $dec bytes, the section headers give $2"
  [ "$((hex))" = "$2" ] || fail "$1: hex $hex is not $2"
  if [ -n "${3:-}" ]; then
    local want
    want=$(awk -v n="$2" -v l="$3" 'BEGIN { printf "%.2f", 100 * n / l }')
    echo "$line" | grep -q " $want % of " || fail "$1: not $want % of $3 B"
    echo "$line" | grep -q "($3 B," || fail "$1: region size not $3 B"
  fi
}
check text "$text"
check data "$data"
check bss "$bss"
check flash $((text + data)) "$flash_len"
check RAM $((data + bss)) "$ram_len"
echo "PASS [$BOARD]: make size: text $text, data $data, bss $bss B; flash of $flash_len B, RAM of $ram_len B as the ELF and linker/$BOARD.ld give them"
