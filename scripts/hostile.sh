#!/usr/bin/env bash
# Hostile input and faults, as a new user would try them: each row runs one command and checks its
# exit code, that a failure says exactly one line on stderr, and that nothing is left in --out or
# beside it (no staging folder). Prints one line per row and a count; exits 1 if any row failed.
#   bash scripts/hostile.sh [BUILD_DIR]        (default build/; the tools must be built)
# Rows marked [matrix] are the cases of issue 13's list; the others are extra cases.
set -uo pipefail
cd "$(dirname "$0")/.."
B="${1:-build}/apps"
export SUMO_HOME=/usr/share/sumo
T=$(mktemp -d /tmp/shm_hostile.XXXXXX)
trap 'rm -rf "$T"' EXIT
O="$T/out"            # every row's --out
rows=0
held=0
failed=()

# row KIND EXPECTED_CODE COMMAND...   (KIND: matrix | extra)
row() {
  local kind=$1 want=$2
  shift 2
  rows=$((rows + 1))
  rm -rf "$O" "$T"/.out.staging-*
  local err code
  if declare -F "$1" >/dev/null; then err=$("$@" 2>&1 >/dev/null); else err=$(timeout 600 "$@" 2>&1 >/dev/null); fi
  code=$?
  local lines
  lines=$(printf '%s' "$err" | grep -c '' || true)
  local why=""
  [ "$code" -eq "$want" ] || why="exit $code, expected $want"
  if [ "$want" -ne 0 ] && [ "$lines" -ne 1 ]; then why="${why:+$why; }$lines lines on stderr"; fi
  if [ "$want" -ne 0 ] && [ -e "$O" ]; then why="${why:+$why; }--out exists"; fi
  if compgen -G "$T/.out.staging-*" >/dev/null; then why="${why:+$why; }staging folder left"; fi
  local shown="${*#"$B/"}"
  shown="${shown//$PATH/\$PATH}"
  if [ -z "$why" ]; then
    held=$((held + 1))
    printf 'ok   [%s] %s\n       %s\n' "$kind" "${shown//$T/T}" "$(printf '%s' "$err" | tail -1 | cut -c1-160)"
  else
    failed+=("$shown")
    printf 'FAIL [%s] %s: %s\n       %s\n' "$kind" "${shown//$T/T}" "$why" "$(printf '%s' "$err" | tail -3 | tr '\n' ' ' | cut -c1-300)"
  fi
}

yaml() { printf '%b' "$2" > "$T/$1.yaml"; echo "$T/$1.yaml"; }
C="$B/shm_cosim --quiet"
D="--duration 1 --out $O"
NOTRAFFIC='traffic:\n  backend: none\n  density: none\n'

# 1. Values the validator allows that once crashed or ran out of memory.
row matrix 2 $C --config "$(yaml scan "uav:\n  scan_range_m: 0.01\n")" --cracks 1 --episodes 1 --out "$O"
row matrix 2 $C --config "$(yaml cell "deck:\n  cell_size_m: 0.01\n")" --cracks 1 --episodes 1 --out "$O"
row matrix 2 $C --config "$(yaml cov "${NOTRAFFIC}deck:\n  coverage_resolution_m: 1e-6\n")" --cracks 1 --out "$O"
row matrix 2 $C --config "$(yaml occ "traffic:\n  occupancy_resolution_m: 1e-4\n")" $D
row extra 2 $C --config "$(yaml res "deck:\n  resolution_m: 1e-5\n")" --cracks 1 --episodes 1 --out "$O"
row extra 0 $C --config "$(yaml alt "uav:\n  altitude_m: 1e-9\n")" --cracks 1 --episodes 1 --out "$O"  # legal: runs
row extra 2 $C --config "$(yaml limit "limits:\n  max_raster_mb: 0\n")" $D

# 2. SUMO that cannot run: no display for sumo-gui, a port that is taken, a SUMO that never answers.
row matrix 2 env -u DISPLAY -u WAYLAND_DISPLAY $C --gui $D
/usr/bin/python3 -c 'import socket,time,sys; s=socket.socket(); s.bind(("127.0.0.1",0)); s.listen(1); print(s.getsockname()[1], flush=True); time.sleep(600)' > "$T/port" &
taker=$!
while [ ! -s "$T/port" ]; do sleep 0.1; done
row extra 2 $C --traci --config "$(yaml port "traffic:\n  port: $(cat "$T/port")\n")" $D
kill "$taker"
mkdir -p "$T/bin"
cat > "$T/bin/sumo" <<'EOF'
#!/usr/bin/python3
import socket, sys
port = int(sys.argv[sys.argv.index('--remote-port') + 1])
s = socket.socket()
s.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
s.bind(('127.0.0.1', port))
s.listen(1)
c, _ = s.accept()
while c.recv(4096):
    pass
EOF
chmod +x "$T/bin/sumo"
row matrix 2 env PATH="$T/bin:$PATH" $C --traci --config "$(yaml hang "traffic:\n  step_timeout_s: 0.3\n")" $D
row extra 2 $C --config "$(yaml timeout "traffic:\n  step_timeout_s: -1\n")" $D

# A TraCI SUMO killed mid-run.
dead_sumo() {
  $C --density high --episodes 20 --traci --out "$O" 2>"$T/dead.err" >/dev/null &
  local pid=$! port="" sumo=""
  # libtraci starts sumo through a shell, so it is no child of the run: find it by its TraCI port.
  while [ -z "$sumo" ] && kill -0 "$pid" 2>/dev/null; do
    sleep 0.5
    port=$(ss -tnp 2>/dev/null | grep "pid=$pid," | awk '{print $5}' | sed 's/.*://' | head -1)
    [ -n "$port" ] && sumo=$(pgrep -f -- "--remote-port $port\$" || true)
  done
  sleep 2
  [ -n "$sumo" ] && kill -9 $sumo
  wait "$pid"
  local code=$?
  cat "$T/dead.err" >&2
  return $code
}
row matrix 2 dead_sumo

# 3. Flags and configs that would ignore the user, never end, or wrap around.
row matrix 2 $C --config "$T" $D
row matrix 2 $B/shm_detect --config "$T" README.md
row matrix 2 $C --duration inf --out "$O"
row matrix 2 $C --duration nan --out "$O"
row extra 2 $C --duration 1e300 --out "$O"
row matrix 2 $C --seed -1 $D
row matrix 2 $C --config "$(yaml dup "traffic:\n  density: low\n  density: high\n")" $D
row extra 2 $C --config "$(yaml empty "")" --episodes 0 --out "$O"
row extra 2 $C --config /dev/null/x $D
row extra 2 $C --config "$(yaml bin "\x00\x01\xff\xfe{{[[")" $D
row extra 2 $C --config "$(yaml deep "$(printf '[%.0s' $(seq 1 5000))")" $D
row extra 2 $C --net "$T" $D
row extra 2 $C --net /dev/zero $D
row extra 2 $C --episodes 99999999999 --out "$O"
touch "$T/file"
row extra 2 $C --density high --out "$T/file/x" --duration 1

# 4. Files: FCD replay, recording into a read-only folder.
printf '<fcd-export>\n<timestep time="1">\n<vehicle id="a" x="zz" y="0" angle="0" speed="1"/>\n</timestep>\n</fcd-export>\n' > "$T/badnum.xml"
printf '<fcd-export>\n<timestep time="2"/>\n<timestep time="1"/>\n</fcd-export>\n' > "$T/order.xml"
row matrix 2 $C --config "$(yaml fcd1 "traffic:\n  backend: fcd\n  fcd_input: $T/badnum.xml\n")" $D
row matrix 2 $C --config "$(yaml fcd2 "traffic:\n  backend: fcd\n  fcd_input: $T/order.xml\n")" $D
row extra 2 $C --config "$(yaml fcd3 "traffic:\n  backend: fcd\n  fcd_input: $T/missing.xml\n")" $D
# A folder no one may write into; /proc also holds for root, whom permissions do not stop.
mkdir -p "$T/ro"
chmod 555 "$T/ro"
ro="$T/ro"
[ "$(id -u)" -eq 0 ] && ro=/proc
row matrix 2 $C --record "$ro/v.mp4" --config "$(yaml none "$NOTRAFFIC")" --cracks 1 --episodes 1 --out "$O"
row extra 2 $C --record "$T/file/v.mp4" --config "$T/none.yaml" --cracks 1 --episodes 1 --out "$O"
row extra 2 $C --record "$T/v.avi" --episodes 1 --out "$O"

# 5. Images: a 32000 x 32000 PNG (1 MB on disk), a symlink, a folder as an image.
/usr/bin/python3 - "$T/huge.png" <<'EOF'
import struct, sys, zlib
w = h = 32000
def chunk(t, d): return struct.pack('>I', len(d)) + t + d + struct.pack('>I', zlib.crc32(t + d) & 0xffffffff)
z = zlib.compressobj(9)
raw = b''.join(z.compress(b'\0' + bytes(w)) for _ in range(h)) + z.flush()
open(sys.argv[1], 'wb').write(b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', w, h, 8, 0, 0, 0, 0)) +
                              chunk(b'IDAT', raw) + chunk(b'IEND', b''))
EOF
ln -s "$T/huge.png" "$T/link.png"
row matrix 2 $B/shm_detect --quiet "$T/huge.png"
row extra 2 $B/shm_detect --quiet "$T/link.png"
row extra 2 $B/shm_detect --quiet "$T"
row extra 2 $B/shm_detect --quiet "$T/hang.yaml"

# 6. Training: a bad resume, a bad flag.
row extra 2 $B/shm_train --quiet --resume "$T/nothing"
row extra 2 $B/shm_train --quiet --steps -5 --out "$O"
row extra 2 $B/shm_train --quiet --checkpoint-every-s -1 --steps 10 --out "$O"

# 7. Inputs that are not files, and messages. Every input path is read only if it is a regular file
# and within its cap (core/input_file.hpp); `timeout 30` turns a hang into a failed row.
# says PATTERN COMMAND...: the command's run, failing (exit 99) unless its stderr matches PATTERN
# and is at most 1000 bytes (a value quoted in a message is cut).
says() {
  local want=$1
  shift
  local err code
  if declare -F "$1" >/dev/null; then err=$("$@" 2>&1 >/dev/null); else err=$(timeout 30 "$@" 2>&1 >/dev/null); fi
  code=$?
  printf '%s\n' "$err" >&2
  [ ${#err} -le 1000 ] && printf '%s' "$err" | grep -q -- "$want" || return 99
  return $code
}
# py CODE: the Python snippet CODE run against the built package; a RuntimeError or ValueError is
# said on one line and exit 2, anything else (a traceback, a signal) fails the row.
PY="$(cd "${1:-build}" && pwd)/python"
py() {
  # main() under the __main__ guard: VectorEnv's worker processes import this file again.
  printf 'import sys\nimport shm_traffic\nfrom shm_traffic import _core\nSMALL = dict(traffic__backend="none", camera__frame_px=64, env__max_steps=40)\ndef main():\n%s\nif __name__ == "__main__":\n    try:\n        main()\n    except (RuntimeError, ValueError) as e:\n        print(f"python: {type(e).__name__}: {e}", file=sys.stderr)\n        sys.exit(2)\n' \
    "$(printf '%s\n' "$1" | sed 's/^/    /')" > "$T/row.py"
  timeout 60 env PYTHONPATH="$PY" /usr/bin/python3 "$T/row.py"
}
mkfifo "$T/fifo"
FIFO="$T/fifo"
$B/shm_train_cnn --quiet --make-dataset "$T/ds" --images 4 --seed 1 >/dev/null
# A FIFO with no writer, for every flag and key that names an input file.
row matrix 2 says 'a FIFO' $C --config "$FIFO" $D
row matrix 2 says 'a FIFO' $C --model "$FIFO" --cracks 1 --episodes 1 --out "$O"
row matrix 2 says 'traffic.fcd_input.*a FIFO' $C --config "$(yaml fcdfifo "traffic:\n  backend: fcd\n  fcd_input: $FIFO\n")" $D
row matrix 2 says 'a FIFO' $B/shm_detect --quiet --config "$FIFO" README.md
row matrix 2 says 'a FIFO' $B/shm_train_cnn --quiet --dataset "$T/ds" --init "$FIFO" --epochs 1 --out "$T/m.shmnn"
row matrix 2 says 'a FIFO' py "shm_traffic.BridgeInspectionEnv(config='$FIFO', **SMALL)"
row extra 2 says 'a FIFO' $C --net "$FIFO" $D
row extra 2 says 'a FIFO' $C --config "$(yaml netfifo "net: $FIFO\n")" $D
row extra 2 says 'a FIFO' $B/shm_detect --quiet --detector cnn --model "$FIFO" README.md
row extra 2 says 'a FIFO' $B/shm_detect --quiet "$FIFO"
row extra 2 says 'a FIFO' $B/shm_train --quiet --config "$FIFO" --steps 64 --out "$O"
row extra 2 says 'a FIFO' $B/shm_train --quiet --bridge "$FIFO" --steps 64 --out "$O"
mkdir -p "$T/cells"
ln -s "$FIFO" "$T/cells/summary.json"
row extra 2 says 'a FIFO' $B/shm_report --cells "$T/cells" --out "$O"
row extra 2 says 'a FIFO' py "shm_traffic.load_policy('$FIFO')"
row extra 2 says 'a FIFO' py "shm_traffic.BridgeInspectionEnv(net='$FIFO', **SMALL)"
# Devices that never end, and a folder, where a file is expected.
row matrix 2 says 'a character device' $C --config /dev/zero $D
row matrix 2 says 'a character device' $C --config /dev/urandom $D
row matrix 2 says 'a character device' $C --model /dev/zero --cracks 1 --episodes 1 --out "$O"
row matrix 2 says 'a character device' $C --model /dev/urandom --cracks 1 --episodes 1 --out "$O"
row extra 2 says 'a character device' $B/shm_detect --quiet --config /dev/urandom README.md
row extra 2 says 'a character device' $B/shm_detect --quiet --detector cnn --model /dev/zero README.md
row extra 2 says 'a character device' $B/shm_train_cnn --quiet --dataset "$T/ds" --init /dev/urandom --epochs 1 --out "$T/m.shmnn"
mkdir -p "$T/cells2"
echo '{"runs": []}' > "$T/cells2/summary.json"
row extra 2 says 'a character device' $B/shm_report --cells "$T/cells2" --detectors /dev/zero --out "$O"
row extra 2 says 'a directory' $C --model "$T" --cracks 1 --episodes 1 --out "$O"
row extra 2 says 'a character device' py 'shm_traffic.BridgeInspectionEnv(config="/dev/zero", **SMALL)'
# Sizes: a file over its cap is refused before it is parsed.
/usr/bin/python3 -c "import sys; open(sys.argv[1], 'w').write('traffic:\n  density: ' + 'x' * 50_000_000 + '\n')" "$T/huge.yaml"
/usr/bin/python3 -c "import sys; open(sys.argv[1], 'w').write('traffic:\n  density: ' + 'x' * 3_000_000 + '\n')" "$T/long.yaml"
row matrix 2 says 'bytes, over the 4 MB' $C --config "$T/huge.yaml" $D
row matrix 2 says "traffic.density = 'xxx.*' (3000000 bytes) must be one of" $C --config "$T/long.yaml" $D
row extra 2 says 'bytes) must be one of' $C --density "$(printf 'x%.0s' $(seq 1 100000))" $D
row extra 2 says "unknown key 'xxx.*' (1000 bytes)" $C --config "$(yaml longkey "$(printf 'x%.0s' $(seq 1 1000)): 1\n")" $D
row extra 2 says 'the key there is 100000 bytes; a YAML key ends at 1024' $C --config "$(yaml longerkey "$(printf 'x%.0s' $(seq 1 100000)): 1\n")" $D
row extra 2 says "density=: traffic.density = 'xxx.*' (50000000 bytes) must be one of" py 'shm_traffic.BridgeInspectionEnv(density="x" * 50_000_000, **SMALL)'
row extra 2 says "env.max_steps = 'xxx.*' (50000000 bytes) is not an integer" py 'shm_traffic.BridgeInspectionEnv(**dict(SMALL, env__max_steps="x" * 50_000_000))'
# YAML: aliases of aliases (billion laughs), nesting deeper than a config goes.
bomb="a0: &a0 [x, x, x, x, x, x, x, x, x]\n"
for i in 1 2 3 4 5 6 7 8 9; do bomb+="a$i: &a$i [$(printf "*a$((i - 1)), %.0s" 1 2 3 4 5 6 7 8)*a$((i - 1))]\n"; done
row matrix 2 says 'more than 100000 YAML nodes with its aliases expanded' $C --config "$(yaml bomb "$bomb")" $D
row extra 2 says 'more than 100000 YAML nodes' $B/shm_detect --quiet --config "$T/bomb.yaml" README.md
row extra 2 says 'more than 100000 YAML nodes' $B/shm_train --quiet --config "$T/bomb.yaml" --steps 64 --out "$O"
mapbomb="a0: &a0 {a: 1, b: 1, c: 1, d: 1, e: 1, f: 1, g: 1, h: 1}\n"
for i in 1 2 3 4 5 6 7 8 9; do mapbomb+="a$i: &a$i [$(printf "*a$((i - 1)), %.0s" 1 2 3 4 5 6 7)*a$((i - 1))]\n"; done
row extra 2 says 'more than 100000 YAML nodes' $C --config "$(yaml mapbomb "$mapbomb")" $D
deep=""
for i in $(seq 0 99); do deep+="$(printf '%*s' $((2 * i)) '')k$i:\n"; done
row matrix 2 says 'YAML nested more than 64 levels deep' $C --config "$(yaml deepblock "$deep")" $D
row extra 2 says 'levels deep, past the parser.s limit' $C --config "$(yaml deepflow "$(printf '{a: %.0s' $(seq 1 5000))")" $D
row extra 2 says 'levels deep, past the parser.s limit' $C --config "$T/deep.yaml" $D
# Wrong causes once: a 20-digit seed, a path past PATH_MAX.
row matrix 2 says 'is over 18446744073709551615' $C --seed 99999999999999999999 $D
row extra 2 says 'seed = 18446744073709551616 is out of range \[0, 18446744073709551615\]' $C --config "$(yaml seed20 "seed: 18446744073709551616\n")" $D
row extra 0 $C --config "$(yaml seedmax "${NOTRAFFIC}seed: 18446744073709551615\n")" --cracks 1 --episodes 1 --out "$O"
long="$T/$(printf 'a%.0s' $(seq 1 5000))"
row matrix 2 says 'over the system.s PATH_MAX' $C --config "$long" $D
row extra 2 says 'over the system.s PATH_MAX' $C --net "$long" $D
row extra 2 says 'over the system.s PATH_MAX' $C --model "$long" --cracks 1 --episodes 1 --out "$O"
row extra 2 says 'over the system.s NAME_MAX' $C --config "$T/$(printf 'b%.0s' $(seq 1 300))" $D
# A net SUMO's XML parser rejects: its lines are folded into the one line.
sed 's|</edge>|</edg>|' sumo_scenarios/bridge/bridge.net.xml > "$T/mismatched.net.xml"
row matrix 2 says "expected end of tag 'edge'" $C --net "$T/mismatched.net.xml" $D
row extra 2 says "expected end of tag 'edge'" $C --traci --net "$T/mismatched.net.xml" $D
# An image whose compressed data stops short under a matching checksum: libpng's own complaint.
/usr/bin/python3 - "$T/short.png" <<'PNG'
import struct, sys, zlib
def chunk(t, d): return struct.pack('>I', len(d)) + t + d + struct.pack('>I', zlib.crc32(t + d) & 0xffffffff)
raw = zlib.compress(b''.join(b'\0' + bytes([128] * 64 * 3) for _ in range(64)))
open(sys.argv[1], 'wb').write(b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', 64, 64, 8, 2, 0, 0, 0)) +
                              chunk(b'IDAT', raw[:len(raw) // 2]) + chunk(b'IEND', b''))
PNG
row extra 2 says 'the decoder rejected it (libpng error' $B/shm_detect --quiet "$T/short.png"
head -c 60000 sumo_scenarios/bridge/bridge.net.xml > "$T/cut.net.xml"
row extra 2 $C --net "$T/cut.net.xml" $D
{ head -c 130000 sumo_scenarios/bridge/bridge.net.xml | sed '$d'; echo '</net'; } > "$T/unclosed.net.xml"
row extra 2 $C --net "$T/unclosed.net.xml" $D
# Python calls out of order: a RuntimeError, never a signal.
row matrix 2 says 'action_masks() before reset()' py 'shm_traffic.BridgeInspectionEnv(**SMALL).action_masks()'
row extra 2 says 'metrics() before reset()' py 'shm_traffic.BridgeInspectionEnv(**SMALL).metrics()'
row extra 2 says 'render() before reset()' py 'shm_traffic.BridgeInspectionEnv(render_mode="rgb_array", **SMALL).render()'
row extra 2 says 'frame() before reset()' py '_core.CoreEnv("", "", [("traffic.backend", "none")], "per-episode", 1).frame()'
row matrix 2 says 'step() on a closed' py 'env = shm_traffic.BridgeInspectionEnv(**SMALL)
env.reset(seed=1)
env.close()
env.step(0)'
row extra 2 says 'reset() on a closed' py 'env = shm_traffic.BridgeInspectionEnv(**SMALL)
env.close()
env.reset()'
row extra 2 says 'has no valid action' py 'import numpy as np
n, _ = _core.space_sizes("", [])
shm_traffic.load_policy().act(np.zeros(n, dtype=np.float32), np.zeros(5, dtype=np.int8))'
row extra 2 says 'step() before reset()' py 'import numpy as np
shm_traffic.VectorEnv(2, backend="processes", **SMALL).step(np.zeros(2, dtype=int))'
row extra 2 says 'reset() on a closed VectorEnv' py 'venv = shm_traffic.VectorEnv(2, traffic_mode="continuing", **SMALL)
venv.close()
venv.reset(seed=0)'
# Under mpirun every rank fails alike; rank 0 alone says so (-q: mpirun's own notice of the exit).
if command -v mpirun >/dev/null; then
  MPI="mpirun --allow-run-as-root --oversubscribe -q -np 2"
  row matrix 2 says 'a FIFO' $MPI $C --config "$FIFO" $D
  row extra 2 says 'more than 100000 YAML nodes' $MPI $C --config "$T/bomb.yaml" $D
  row extra 2 says 'is over 18446744073709551615' $MPI $C --seed 99999999999999999999 $D
  row extra 2 says 'a FIFO' $MPI $B/shm_train --quiet --config "$FIFO" --steps 64 --out "$O"
fi
# 8. Outputs: a user's folder is never touched, a full disk never ends in silence, a run folder in use
#    is refused. Each function runs the tool, then checks the user's files; a harmed file is exit 99.
U="$T/user"           # a folder of the user's own
user_folder() {  # user_folder MARKER: U holds the user's files and a file named MARKER
  rm -rf "$U"; mkdir -p "$U/src"
  echo 'int main(){}' > "$U/src/main.c"; echo 'chapter 1' > "$U/thesis.txt"; echo '{}' > "$U/$1"
}
intact() {  # exit code $1 unless the user's files in U changed
  local code=$1
  [ "$(cat "$U/src/main.c" 2>/dev/null)" = 'int main(){}' ] && [ "$(cat "$U/thesis.txt" 2>/dev/null)" = 'chapter 1' ] || code=99
  compgen -G "$T/.user.staging-*" >/dev/null && code=98
  return $code
}
NONE_CFG=$(yaml none8 "${NOTRAFFIC}camera:\n  frame_px: 64\n")
SURVEY="--config $NONE_CFG --policy lawnmower --cracks 1 --episodes 1"
TINY=$(yaml tiny8 "${NOTRAFFIC}camera:\n  frame_px: 64\ncracks:\n  count: 2\nenv:\n  max_steps: 100\nppo:\n  hidden: [8, 8]\n  buffer: 32\n  minibatch: 16\n  epochs: 1\n")
cosim_into_user() { user_folder "$1"; $C $SURVEY --out "$U"; intact $?; }
report_into_user() { user_folder report.json; $B/shm_report --cells "$O.cells" --out "$U"; intact $?; }
train_into_user() { user_folder policy.shmnn; $B/shm_train --quiet --config "$TINY" --steps 32 --eval-episodes 0 --out "$U"; intact $?; }
dataset_into_user() { user_folder Positive; $B/shm_train_cnn --quiet --make-dataset "$U" --images 2; intact $?; }
tiles_into_user() { user_folder Negative; $B/shm_train_cnn --quiet --make-tiles "$U" --frames 1; intact $?; }
cosim_into_link() { user_folder summary.json; ln -sfn "$U" "$T/link8"; $C $SURVEY --out "$T/link8"; intact $?; }
added_to_run() {  # a results folder the user then added a file to
  rm -rf "$U"; $C $SURVEY --out "$U" 2>/dev/null || return 97
  mkdir -p "$U/src"; echo 'int main(){}' > "$U/src/main.c"; echo 'chapter 1' > "$U/thesis.txt"
  $C $SURVEY --out "$U"; intact $?
}
report_over_cosim() { rm -rf "$U"; $C $SURVEY --out "$U" 2>/dev/null || return 97; $B/shm_report --cells "$U" --out "$U"; }
patches_into_user() { user_folder train; $B/shm_train_cnn --quiet --make-patches "$U" --photos "$T/set8" --patch 32; intact $?; }
report_into_link() { user_folder report.json; ln -sfn "$U" "$T/link8"; $B/shm_report --cells "$O.cells" --out "$T/link8"; intact $?; }
train_over_finished() {  # a finished run is continued with --resume only, never overwritten
  rm -rf "$U"; $B/shm_train --quiet --config "$TINY" --steps 32 --eval-episodes 0 --out "$U" 2>/dev/null || return 97
  local before; before=$(md5sum "$U/policy.shmnn")
  $B/shm_train --quiet --config "$TINY" --steps 32 --eval-episodes 0 --out "$U"
  local code=$?
  [ "$(md5sum "$U/policy.shmnn")" = "$before" ] || code=99
  return $code
}
cosim_over_own() { rm -rf "$U"; $C $SURVEY --out "$U" 2>/dev/null && $C $SURVEY --out "$U" && [ -f "$U/summary.json" ]; }
$C $SURVEY --out "$O.cells" 2>/dev/null
row extra 2 cosim_into_user summary.json
row extra 2 cosim_into_user shm_manifest.txt
row extra 2 cosim_into_user episodes.csv
row extra 2 report_into_user
row extra 2 train_into_user
row extra 2 dataset_into_user
row extra 2 tiles_into_user
row extra 2 cosim_into_link
row extra 2 added_to_run
row extra 2 report_over_cosim
row extra 2 report_into_link
row extra 2 train_over_finished
row extra 0 cosim_over_own

# A full disk (a 1 MiB tmpfs filled to its last block, where this user may mount one) at every tool's outputs, and stdout to /dev/full.
F="$T/full"
mkdir -p "$F"
if mount -t tmpfs -o size=1m tmpfs "$F" 2>/dev/null; then
  trap 'umount "$F" 2>/dev/null; rm -rf "$T"' EXIT
  fill() { rm -rf "${F:?}"/* "$F"/.[!.]* 2>/dev/null; cat /dev/zero > "$F/ballast" 2>/dev/null; }  # every block taken
  left() {  # exit code $1 unless something but the ballast is left on the full disk
    local code=$1
    [ "$(ls -A "$F")" = ballast ] || code=96
    return $code
  }
  full_cosim() { fill; $C --config "$NONE_CFG" --policy lawnmower --cracks 10 --episodes 1 --out "$F/out"; left $?; }
  full_record() { fill; $C $SURVEY --record "$F/v.mp4" --out "$O"; left $?; }
  full_report() { fill; $B/shm_report --cells "$O.cells" --out "$F/report"; left $?; }
  full_train() { fill; $B/shm_train --quiet --config "$TINY" --steps 32 --eval-episodes 0 --out "$F/run"; left $?; }
  full_dataset() { fill; $B/shm_train_cnn --quiet --make-dataset "$F/set" --images 40; left $?; }
  row extra 2 full_cosim
  row extra 2 full_record
  row extra 2 full_report
  row extra 2 full_train
  row extra 2 full_dataset
fi
$B/shm_train_cnn --quiet --make-dataset "$T/set8" --images 4 >/dev/null
row extra 2 patches_into_user
row extra 2 sh -c "$B/shm_detect --quiet --dataset $T/set8 >/dev/full"
row extra 2 sh -c "$B/shm_detect --quiet --detector cnn $T/set8/Positive/00001.png >/dev/full"
row extra 2 sh -c "$B/shm_cosim --help >/dev/full"

# Two training runs into one folder at once: the second is refused, naming the first's pid.
two_trainers() {
  rm -rf "$U"
  $B/shm_train --quiet --config "$TINY" --steps 100000 --eval-episodes 0 --out "$U" 2>/dev/null &
  local first=$!
  while [ ! -f "$U/train_args.txt" ] && kill -0 $first 2>/dev/null; do sleep 0.1; done
  $B/shm_train --quiet --resume "$U"
  local code=$?
  kill -INT $first; wait $first
  return $code
}
two_resumes() {
  $B/shm_train --quiet --resume "$U" --stop-after 100000 2>/dev/null &
  local first=$!
  sleep 1
  $B/shm_train --quiet --resume "$U"
  local code=$?
  kill -INT $first; wait $first
  return $code
}
row extra 2 two_trainers
row extra 2 two_resumes

echo "$held of $rows rows held"
[ ${#failed[@]} -eq 0 ]
