#!/bin/sh
# CPU time per GiB per thread of app -> send -> server (docs/performance.md §Network end
# to end): wall time says little on a loaded machine, CPU time per thread does.
# `perf record -e cpu-clock -F 1000` (one sample = 1 ms on a CPU) over
# `glstream run configs/send.toml -- net_upload --mib 1024`, minus the same with
# --mib 64 (start-up, probe, teardown), divided by the 0.9375 GiB between them; threads
# are told apart by process (the app has net_upload, the server the other ZeroMQ I/O
# thread) and name.
# usage: bench/net_send_cpu.sh BUILD_DIR [--set ...]   (needs perf; starts a private Xvfb without $DISPLAY)
set -eu
build=$(cd "$1" && pwd)
shift
here=$(cd "$(dirname "$0")/.." && pwd)
if [ -z "${DISPLAY:-}" ]; then exec "$here/tests/harness/with-xvfb" "$0" "$build" "$@"; fi
work=$(mktemp -d "${TMPDIR:-/tmp}/net-send-cpu.XXXXXX")
trap 'rm -rf "$work"' EXIT
for mib in 1024 64; do
  perf record -q -e cpu-clock -F 1000 -o "$work/$mib.data" -- "$build/bin/glstream" run "$here/configs/send.toml" \
    --set send.statistics=false "$@" -- "$build/bench/net_upload" --mib "$mib" --finishes 10 > "$work/$mib.out" 2>&1
  perf script -i "$work/$mib.data" -F pid,tid,comm > "$work/$mib.txt" 2>/dev/null
done
echo "load $(cut -d' ' -f1-3 /proc/loadavg); $(head -1 "$work/1024.out")"
python3 - "$work/1024.txt" "$work/64.txt" <<'PY'
import collections, sys
def roles(path):
    per, comm, names = collections.Counter(), {}, collections.defaultdict(set)
    for line in open(path):
        f = line.split()
        if len(f) < 2 or "/" not in f[-1]:
            continue
        pid, tid = f[-1].split("/")
        per[(pid, tid)] += 1
        comm[(pid, tid)] = " ".join(f[:-1])
        names[pid].add(comm[(pid, tid)])
    app = next((p for p, n in names.items() if "net_upload" in n), None)
    server = next((p for p, n in names.items() if p != app and any(c.startswith("ZMQbg/IO") for c in n)), None)
    out = collections.Counter()
    for (pid, tid), n in per.items():
        who = "app" if pid == app else "server" if pid == server else "launcher"
        kind = "io" if comm[(pid, tid)].startswith("ZMQbg/IO") else "main" if pid == tid else "other"
        out[f"{who} {kind}"] += n
    return out
big, small = roles(sys.argv[1]), roles(sys.argv[2])
keys = ["app main", "app io", "server main", "server io"]
per_gib = {k: (big[k] - small[k]) / 0.9375 for k in keys}
print("ms of CPU per GiB: " + ", ".join(f"{k} {v:.0f}" for k, v in per_gib.items()) + f", total {sum(per_gib.values()):.0f}")
PY
