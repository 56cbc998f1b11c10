#!/usr/bin/env bash
# Flash and RAM use of a firmware ELF (make size), without the debug sections.
#
#   tools/fw_size.sh ELF [BOARD]
#
# From the ELF's allocated sections (arm-none-eabi-size -A; nothing that is
# not loaded or reserved on the board, so no .debug_*, .comment or
# .ARM.attributes):
#   text   read-only, in flash: .vectors .text .rodata .ARM.exidx
#   data   initialised RAM: .data (its load image is in flash as well)
#   bss    zeroed or reserved RAM: .bss and the .stack reserve
#   flash  text + data                 of the linker's FLASH region
#   RAM    data + bss (stack included) of the linker's RAM region
# each in hex and decimal bytes; flash and RAM also as % of the board's
# memory. The region sizes are the linker's (MEMORY in linker/<board>.ld,
# as the map file beside the ELF records them): mps2-an386 4 MiB SSRAM1 as
# code memory and 4 MiB of data RAM; stm32f405 1 MiB flash, 128 KiB SRAM
# (docs/BOARDS.md). BOARD (a label) defaults to the ELF's directory name.
set -eu
elf=${1:?usage: fw_size.sh ELF [BOARD]}
board=${2:-$(basename "$(dirname "$elf")")}
map=${elf%.elf}.map
[ -f "$elf" ] || { echo "fw_size.sh: no $elf" >&2; exit 1; }
[ -f "$map" ] || { echo "fw_size.sh: no $map (the link writes it beside the ELF)" >&2; exit 1; }

# region LENGTH in bytes, from the map's "Memory Configuration"
region() {
  awk -v r="$1" '/^Memory Configuration/ { on = 1 } on && $1 == r { print strtonum_hex($3); exit }
    function strtonum_hex(s,   n, i, c) {
      n = 0; s = tolower(s); sub(/^0x/, "", s)
      for (i = 1; i <= length(s); i++) { c = index("0123456789abcdef", substr(s, i, 1)) - 1; n = n * 16 + c }
      return n
    }' "$map"
}
flash_len=$(region FLASH)
ram_len=$(region RAM)
[ -n "$flash_len" ] && [ -n "$ram_len" ] || { echo "fw_size.sh: no FLASH/RAM region in $map" >&2; exit 1; }

arm-none-eabi-size -A "$elf" | awk -v board="$board" -v elf="$elf" -v fl="$flash_len" -v rl="$ram_len" '
  function row(name, n, what) { printf "  %-6s %10s %10d  %s\n", name, sprintf("0x%06x", n), n, what }
  function mem(n) { return n >= 1048576 && n % 1048576 == 0 ? (n / 1048576) " MiB" : (n / 1024) " KiB" }
  function pct(name, n, len, region, what) {
    printf "  %-6s %10s %10d  %6.2f %% of %s (%d B, %s)  %s\n", name, sprintf("0x%06x", n), n,
           100 * n / len, mem(len), len, region, what
  }
  $1 ~ /^\.(vectors|text|rodata|ARM\.exidx)$/ { text += $2; tn = tn " " $1 }
  $1 == ".data"  { data += $2 }
  $1 == ".bss"   { bss += $2; bss_only = $2 }
  $1 == ".stack" { bss += $2; stack = $2 }
  END {
    printf "%s (%s): debug sections left out\n", board, elf
    printf "  %-6s %10s %10s\n", "", "hex", "decimal"
    row("text", text, "flash:" tn)
    row("data", data, "RAM: .data (and its load image in flash)")
    row("bss", bss, sprintf("RAM: .bss %d + .stack %d", bss_only, stack))
    pct("flash", text + data, fl, "FLASH", "text + data")
    pct("RAM", data + bss, rl, "RAM", sprintf("data + bss, of which stack %d", stack))
  }'
