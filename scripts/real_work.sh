# Sourced by the real-photo evaluations (eval_real.sh, eval_concrete.sh): WORK is SHM_REAL_WORK, kept
# for the user, or a temporary folder removed when the script exits.
if [[ -n "${SHM_REAL_WORK:-}" ]]; then
  WORK="$SHM_REAL_WORK"
  mkdir -p "$WORK"
else
  WORK="$(mktemp -d)"
  trap 'rm -rf "$WORK"' EXIT
fi
