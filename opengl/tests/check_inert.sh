#!/bin/sh
# A process that makes no GL call is untouched by the preloaded interposer: same output,
# nothing on stderr, no config read (GLSTREAM_CONFIG names a missing file).
set -u
lib=$1
# In sanitizer builds, ASan's runtime must come before the instrumented interposer.
[ -n "${GLS_SANITIZER_PRELOAD:-}" ] && lib="$GLS_SANITIZER_PRELOAD:$lib"
out=$(LD_PRELOAD=$lib GLSTREAM_CONFIG=/nonexistent/glstream.toml sh -c 'echo ok; true' 2>/tmp/gls_inert_err.$$)
rc=$?
err=$(cat /tmp/gls_inert_err.$$); rm -f /tmp/gls_inert_err.$$
[ $rc -eq 0 ] || { echo "FAIL: rc $rc"; exit 1; }
[ "$out" = ok ] || { echo "FAIL: stdout '$out'"; exit 1; }
[ -z "$err" ] || { echo "FAIL: stderr: $err"; exit 1; }
# No threads were started in the preloaded process: /proc/self/task has one entry.
tasks=$(LD_PRELOAD=$lib sh -c 'ls /proc/$$/task | wc -l')
[ "$tasks" -eq 1 ] || { echo "FAIL: $tasks threads"; exit 1; }
echo ok
