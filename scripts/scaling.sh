#!/usr/bin/env bash
# Time and peak memory of arcsweep's subcommands against the input size n, 1k to 1M curves
# (docs/benchmarks.md, "Scaling to a million curves"):
#
#   scripts/scaling.sh OUTDIR
#   /usr/bin/python3 scripts/plot_scaling.py OUTDIR/scaling.csv docs/scaling.png
#
# Writes the inputs to OUTDIR/inputs/ (scripts/scaling_inputs.py, unless they are there), each
# run's JSON to OUTDIR/json/, and OUTDIR/scaling.csv, one row per command and n:
#   arrange        arcsweep arrange short-segments-N.curves --json
#   decompose      arcsweep decompose closed-polygons-N.curves --json
#   approx         arcsweep approx star-N.svg --lines --tolerance 0.1 -o OUT.curves --json
#   decompose-svg  arcsweep decompose star-N.svg --lines --tolerance 0.1 --json
#   floor          arcsweep arrange one-segment.curves --json (n = 1: start-up alone)
# Time is user + system CPU time (of the child, from wait4), so that another process on the machine costs
# less than it would in wall-clock time; the best of REPEAT runs (default 3) for n <= 100k, one
# run above. Peak memory is the process's peak resident set (the JSON's peak_rss_mb, ru_maxrss),
# the smallest of the runs. bytes_per_vertex is that peak over the output's vertices (the
# arrangement's), where there are vertices: all of the process's memory, its code included.
# bytes_per_vertex_above_floor: the same less the floor's peak (start-up and code: the peak of
# arrange on one segment), the memory of the data alone.
# load: the 1-minute load average before the row's first run (2 cores: above 1, something else ran).
#
# Environment: ARCSWEEP (default build/tools/arcsweep), SIZES (default "1k 3k 10k 30k 100k 300k
# 1M"), REPEAT (default 3), PYTHON (default /usr/bin/python3, for the inputs and the JSON).
set -euo pipefail
if [ $# -ne 1 ]; then
  sed -n '2,7p' "$0" >&2
  exit 2
fi
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
arcsweep="${ARCSWEEP:-build/tools/arcsweep}"
sizes="${SIZES:-1k 3k 10k 30k 100k 300k 1M}"
repeat="${REPEAT:-3}"
python="${PYTHON:-/usr/bin/python3}"
out="$1"
inputs="$out/inputs"
[ -x "$arcsweep" ] || { echo "scaling.sh: no arcsweep at $arcsweep (set ARCSWEEP)" >&2; exit 2; }
mkdir -p "$inputs" "$out/json"

missing=()
for s in $sizes; do
  for f in "short-segments-$s.curves" "closed-polygons-$s.curves" "star-$s.svg"; do
    [ -f "$inputs/$f" ] || { missing+=("$s"); break; }
  done
done
if [ ${#missing[@]} -gt 0 ]; then
  "$python" "$here/scaling_inputs.py" "$inputs" --sizes "$(IFS=,; echo "${missing[*]}")"
fi

number() {  # 1k -> 1000, 1M -> 1000000
  case "$1" in
    *k) echo $((${1%k} * 1000)) ;;
    *M) echo $((${1%M} * 1000000)) ;;
    *) echo "$1" ;;
  esac
}

csv="$out/scaling.csv"
echo "command,n,input,input_curves,vertices,pieces,cpu_s,wall_s,peak_rss_mb,bytes_per_vertex,bytes_per_vertex_above_floor,runs,load,status" > "$csv"
load_before="$(cut -d' ' -f1-3 /proc/loadavg)"

# measure FILE COMMAND...: runs COMMAND, writes "CPU WALL" to FILE (user + system seconds of the
# child, to the microsecond, from wait4; wall-clock seconds), or "failed STATUS".
measure() {
  local file="$1"
  shift
  "$python" -c '
import os, subprocess, sys, time
t = time.perf_counter()
p = subprocess.Popen(sys.argv[2:])
_, status, ru = os.wait4(p.pid, 0)
wall = time.perf_counter() - t
code = os.waitstatus_to_exitcode(status)
with open(sys.argv[1], "w") as f:
    f.write("%.4f %.4f\n" % (ru.ru_utime + ru.ru_stime, wall) if code == 0 else "failed exit status %d\n" % code)
' "$file" "$@"
}

# run NAME SIZE INPUT ARGS...: the best of the runs of `arcsweep ARGS... --json --quiet`, one CSV row.
run() {
  local name="$1" size="$2" input="$3"
  shift 3
  local n load runs best_cpu="" best_wall="" best_rss="" json="$out/json/$name-$size.json" status=ok
  n="$(number "$size")"
  load="$(cut -d' ' -f1 /proc/loadavg)"
  runs="$repeat"
  [ "$n" -le 100000 ] || runs=1
  for ((i = 0; i < runs; i++)); do
    measure "$out/time.txt" "$arcsweep" "$@" --json --quiet > "$json.tmp"
    read -r cpu wall < "$out/time.txt"
    if [ "$cpu" = failed ]; then
      status="$(cut -d' ' -f2- "$out/time.txt")"
      echo "scaling.sh: $name $size failed ($status): $arcsweep $*" >&2
      break
    fi
    mv "$json.tmp" "$json"
    if [ -z "$best_cpu" ] || awk "BEGIN { exit !($cpu < $best_cpu) }"; then best_cpu="$cpu"; fi
    if [ -z "$best_wall" ] || awk "BEGIN { exit !($wall < $best_wall) }"; then best_wall="$wall"; fi
    local rss
    rss="$("$python" -c 'import json, sys; print(json.load(open(sys.argv[1]))["peak_rss_mb"])' "$json")"
    if [ -z "$best_rss" ] || awk "BEGIN { exit !($rss < $best_rss) }"; then best_rss="$rss"; fi
  done
  rm -f "$json.tmp"
  if [ "$status" != ok ]; then
    echo "$name,$n,$input,,,,,,,,,$runs,$load,$status" >> "$csv"
    return
  fi
  "$python" - "$name" "$n" "$inputs/$input" "$json" "$best_cpu" "$best_wall" "$best_rss" "$runs" "$load" "${floor_rss:-}" >> "$csv" <<'EOF'
import json, os, sys
name, n, path, jpath, cpu, wall, rss, runs, load, floor = sys.argv[1:]
j = json.load(open(jpath))
if path.endswith(".curves"):  # its records
    curves = sum(1 for line in open(path) if line[:2] in ("S ", "A ", "C "))
else:  # the SVG's curves, as approx counted them
    curves = json.load(open(os.path.join(os.path.dirname(jpath), "approx-%s.json" % os.path.basename(jpath).split("-")[-1][:-5])))["input_curves"]["total"]
vertices = j.get("vertices", "")
pieces = {"arrange": "", "floor": "", "approx": j.get("arcs", 0) + j.get("segments", 0) + j.get("circles", 0)}.get(name, j.get("trapezoids"))
bpv = "%.0f" % (float(rss) * 2**20 / vertices) if vertices and name != "floor" else ""
above = "%.0f" % ((float(rss) - float(floor)) * 2**20 / vertices) if bpv and floor else ""
print(f"{name},{n},{os.path.basename(path)},{curves},{vertices},{pieces},{cpu},{wall},{float(rss):.1f},{bpv},{above},{runs},{load},ok")
EOF
  tail -n 1 "$csv" >&2
}

# The floor: what any run costs (start-up, the code mapped in: the CLI links the GL stack).
printf 'S 0 0 1 0\n' > "$inputs/one-segment.curves"
run floor 1 one-segment.curves arrange "$inputs/one-segment.curves"
floor_rss="$("$python" -c 'import json, sys; print(json.load(open(sys.argv[1]))["peak_rss_mb"])' "$out/json/floor-1.json")"
for s in $sizes; do
  run arrange "$s" "short-segments-$s.curves" arrange "$inputs/short-segments-$s.curves"
  run decompose "$s" "closed-polygons-$s.curves" decompose "$inputs/closed-polygons-$s.curves"
  run approx "$s" "star-$s.svg" approx "$inputs/star-$s.svg" --lines --tolerance 0.1 -o "$out/star-$s.curves"
  run decompose-svg "$s" "star-$s.svg" decompose "$inputs/star-$s.svg" --lines --tolerance 0.1
done
rm -f "$out/time.txt" "$out"/star-*.curves
echo "scaling.sh: $csv (load average before $load_before, after $(cut -d' ' -f1-3 /proc/loadavg))" >&2
