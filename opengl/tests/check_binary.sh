#!/bin/sh
# Checks the interposer's machine code and exports:
#  - glVertex3f is one load of gls_head and an indirect tail jump (mov + jmp),
#  - dlsym reaches the real dlsym by a jump (so glibc sees the original caller),
#  - exports are exactly the GL/GLX entry points and dlsym (the gls* protocol is private).
set -eu
lib=$1
fail() { echo "FAIL: $*"; exit 1; }
body=$(objdump -d --no-show-raw-insn --disassemble=glVertex3f "$lib" | awk '/<glVertex3f>:/{on=1;next} on&&NF==0{exit} on{print}')
echo "$body"
n=$(printf '%s\n' "$body" | grep -c .)
[ "$n" -eq 2 ] || fail "glVertex3f has $n instructions, want 2"
printf '%s\n' "$body" | sed -n 1p | grep -Eq 'mov +0x[0-9a-f]+\(%rip\),%rax +# [0-9a-f]+ <gls_head>' || fail "first is not mov gls_head(%rip),%rax"
printf '%s\n' "$body" | sed -n 2p | grep -Eq 'jmp +\*0x[0-9a-f]+\(%rax\)' || fail "second is not jmp *off(%rax)"
objdump -d --no-show-raw-insn --disassemble=dlsym "$lib" | grep -Eq 'jmp +\*0x[0-9a-f]+\(%rip\).*real_dlsym' || fail "dlsym does not tail-jump to the real dlsym"
exports=$(nm -D --defined-only "$lib" | awk '$2 ~ /^[TW]$/ {print $3}')
gl=$(printf '%s\n' "$exports" | grep -c '^gl[A-Z]' || true)
glx=$(printf '%s\n' "$exports" | grep -c '^glX' || true)
other=$(printf '%s\n' "$exports" | grep -v '^gl[A-Z]' | grep -v '^dlsym$' | grep -v '^_ZZNSt9once_flag' || true)
echo "exported: $gl gl*/glX* functions ($glx glX*), others: ${other:-none}"
[ -z "$other" ] || fail "unexpected exports: $other"
[ "$glx" -ge 130 ] || fail "only $glx glX* exports"
printf '%s\n' "$exports" | grep -q '^glsWindowCreate$' && fail "the gls* protocol is exported"
printf '%s\n' "$exports" | grep -q '^glBarrierExecCR$' || fail "glBarrierExecCR not exported"
echo ok
