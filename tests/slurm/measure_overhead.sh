# The scheduling overhead of render-frames.sh on the one-node cluster (issue 22's target: 24
# frames at 320x180 through the cluster within 1.5x of one local 'gbr render --frames' run).
# Not a CTest test (it only measures): bash tests/slurm/measure_overhead.sh GBR [REPEATS]
# Alternates a local run and a 4-task cluster run REPEATS times (default 3; alternating, so a
# change in the machine's load hits both), each into a fresh folder, and prints each pair,
# their medians, and where the cluster's extra time went, from the tasks' logs: submission to
# the first task's start, each task's gbr start-up (its first frame against its later ones)
# and the last task's end to --wait's return.
set -euo pipefail
GBR="$(realpath "$1")"
REPEATS="${2:-3}"
HERE="$(cd "$(dirname "$0")" && pwd)"
SOURCE_DIR="$(cd "$HERE/../.." && pwd)"
source "$HERE/one_node_cluster.sh"
export GBR
if why="$(slurm_cluster_unavailable)"; then echo "measure_overhead: $why" >&2; exit 1; fi
WORK="$(mktemp -d)"
chmod 755 "$WORK"
trap 'slurm_cluster_stop; rm -rf "$WORK"' EXIT
slurm_cluster_start "$WORK/cluster"
SCENE="$SOURCE_DIR/scenes/many-lights.json"
now() { echo "${EPOCHREALTIME}"; }

locals=() clusters=()
for ((r = 1; r <= REPEATS; ++r)); do
    mkdir -p "$WORK/local$r"
    t0=$(now)
    "$GBR" render "$SCENE" --frames 0:23 --size 320x180 -o "$WORK/local$r/f.####.exr" 2>"$WORK/local$r.log"
    t1=$(now)
    bash "$SOURCE_DIR/scripts/slurm/render-frames.sh" --tasks 4 --wait --render-args "--size 320x180" \
        "$SCENE" 0:23 "$WORK/farm$r/f.####.exr" >"$WORK/farm$r.out" 2>"$WORK/farm$r.err"
    t2=$(now)
    locals+=("$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.2f", b - a }')")
    clusters+=("$(awk -v a="$t1" -v b="$t2" 'BEGIN { printf "%.2f", b - a }')")
    # From the logs: the tasks' first and last timestamps, and gbr's per-frame milliseconds.
    python3 - "$t1" "$t2" "$WORK/farm$r/logs" "$WORK/local$r.log" <<'PY'
import datetime, glob, re, statistics, sys
submit, returned, logs, local_log = float(sys.argv[1]), float(sys.argv[2]), sys.argv[3], sys.argv[4]
stamp = re.compile(r"(\d{4}-\d\d-\d\dT\d\d:\d\d:\d\d\.\d+)Z")
ms = re.compile(r": wrote .* \((\d+) ms\)")
def seconds(text):
    return datetime.datetime.fromisoformat(text).replace(tzinfo=datetime.timezone.utc).timestamp()
starts, ends, firsts, laters = [], [], [], []
for log in sorted(glob.glob(logs + "/*.log")):
    lines = open(log).read().splitlines()
    times = [seconds(m.group(1)) for l in lines for m in [stamp.search(l)] if m]
    starts.append(times[0]); ends.append(times[-1])
    frame_ms = [int(m.group(1)) for l in lines for m in [ms.search(l)] if m]
    firsts.append(frame_ms[0]); laters += frame_ms[1:]
local_ms = [int(m.group(1)) for l in open(local_log) for m in [ms.search(l)] if m]
print(f"  submission to the first task's start {min(starts) - submit:.2f} s, tasks started over "
      f"{max(starts) - min(starts):.2f} s, ran {min(e - s for s, e in zip(starts, ends)):.2f}.."
      f"{max(e - s for s, e in zip(starts, ends)):.2f} s; the last task's end to --wait's return "
      f"{returned - max(ends):.2f} s")
print(f"  frame ms: tasks' first frames {statistics.median(firsts):.0f} (median of {len(firsts)}), "
      f"their later frames {statistics.median(laters):.0f}; local first {local_ms[0]}, later "
      f"{statistics.median(local_ms[1:]):.0f}")
PY
    echo "run $r: local ${locals[-1]} s, cluster ${clusters[-1]} s"
done
median() { printf '%s\n' "$@" | sort -g | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }'; }
lm=$(median "${locals[@]}") cm=$(median "${clusters[@]}")
echo "medians of $REPEATS: local $lm s, cluster $cm s, ratio $(awk -v a="$cm" -v b="$lm" 'BEGIN { printf "%.2f", a / b }')"
