#!/usr/bin/env bash
# Runs every benchmark of shm_bench once and writes results/benchmarks.jsonl (one JSON object per
# figure, as shm_bench prints them) and results/benchmarks.md (a table of the figures and the machine
# they were measured on). Both files are replaced atomically, only after the whole run succeeded.
set -euo pipefail
cd "$(dirname "$0")/.."
export SUMO_HOME=/usr/share/sumo
[ -f build/CMakeCache.txt ] || cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)" >/dev/null
mkdir -p results
tmp_jsonl=$(mktemp results/.benchmarks.jsonl.XXXXXX)
tmp_md=$(mktemp results/.benchmarks.md.XXXXXX)
trap 'rm -f "$tmp_jsonl" "$tmp_md"' EXIT

load_before=$(cut -d' ' -f1-3 /proc/loadavg)
started=$(date -u +"%Y-%m-%d %H:%M UTC")
./build/apps/shm_bench "$@" >"$tmp_jsonl"
load_after=$(cut -d' ' -f1-3 /proc/loadavg)

cpu=$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -1)
cores=$(nproc)
ram=$(awk '/^MemTotal:/ {printf "%.1f GiB", $2 / 1048576}' /proc/meminfo)
os=$(. /etc/os-release && echo "$PRETTY_NAME")
kernel=$(uname -r)
compiler=$(sed -n 's/^CMAKE_CXX_COMPILER:[^=]*=//p' build/CMakeCache.txt)
compiler="$("${compiler:-c++}" --version | head -1)"
mpi=$(sed -n 's/^SHM_WITH_MPI:BOOL=//p' build/CMakeCache.txt)
mpirun_version=$( (mpirun --version 2>/dev/null || true) | head -1)
commit=$(git rev-parse --short HEAD 2>/dev/null || echo unknown)

/usr/bin/python3 - "$tmp_jsonl" >"$tmp_md" <<PY
import json, sys
rows = [json.loads(l) for l in open(sys.argv[1]) if l.strip()]
print("# Benchmarks\n")
print("\`scripts/bench.sh\` (\`shm_bench\`, every figure measured in the same run; ratios compare figures of this run).\n")
print("| machine | |\n|---|---|")
for k, v in [("date", "$started"), ("commit", "$commit"), ("CPU", "$cpu"), ("cores", "$cores"), ("RAM", "$ram"),
             ("OS", "$os (Linux $kernel)"), ("compiler", "$compiler"), ("MPI", "SHM_WITH_MPI=$mpi, $mpirun_version"),
             ("load average (1, 5, 15 min)", "before $load_before, after $load_after")]:
    print(f"| {k} | {v} |")
print("\n| figure | value | unit | details |\n|---|---|---|---|")
for r in rows:
    extra = ", ".join(f"{k}={v}" for k, v in r.items() if k not in ("name", "value", "unit"))
    v = r["value"]
    val = f"{v:.4g}" if isinstance(v, float) else str(v)
    print(f"| {r['name']} | {val} | {r['unit']} | {extra.replace('|', '/')} |")
PY
chmod 644 "$tmp_jsonl" "$tmp_md"  # mktemp makes them private
mv "$tmp_jsonl" results/benchmarks.jsonl
mv "$tmp_md" results/benchmarks.md
trap - EXIT
echo "wrote results/benchmarks.jsonl and results/benchmarks.md ($(wc -l <results/benchmarks.jsonl) figures)"
