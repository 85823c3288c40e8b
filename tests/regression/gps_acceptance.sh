#!/usr/bin/env bash
# Issue 17's acceptance on a position-only reference, reusing the gate's trajectories of a whole
# simulated trail (no SLAM run of its own): each method's trajectory is scored with
# `lidar_slam eval` against the simulator's RTK-GPS log (gps.nmea and gps.csv) and checked
# against its score on the exact poses (the gate's own result.json):
#   - |drift_pct(GPS) - drift_pct(exact)| <= 0.25 points, and within the stated 1-sigma;
#   - the vertical drift within 1 m of the exact one, or within its stated 1-sigma (a start roll
#     the log cannot fix must show as a wide vertical uncertainty, never as false precision);
#   - the same ranking of methods as on the exact poses.
#
#   tests/regression/gps_acceptance.sh BIN SIM_DIR COMPARE_DIR OUT_DIR
#
# Exit code 0 when every check holds, 3 when one fails (named on stdout), 2 on a missing input.
set -uo pipefail
if [[ $# -ne 4 ]]; then
  echo "usage: $0 BIN SIM_DIR COMPARE_DIR OUT_DIR" >&2
  exit 2
fi
BIN=$1 SIM=$2 CMP=$3 OUT=$4
mkdir -p "$OUT"

# The number after "key": on its own line of a result.json (written pretty-printed).
value() { grep -m1 "^  \"$2\": " "$1" | sed -E 's/.*: ([-0-9.eE+]+),?$/\1/'; }

failed=0
check() {  # check NAME CONDITION-IN-AWK VALUES...
  local name=$1 cond=$2
  shift 2
  if awk -v a="$1" -v b="$2" -v s="$3" "BEGIN { exit !($cond) }"; then
    echo "  ok   $name"
  else
    echo "  FAIL $name"
    failed=1
  fi
}

ranking() {  # methods in order of drift, from "method drift" lines
  sort -k2,2g | awk '{printf "%s ", $1}'
}

exact_rank="" 
for ref in gps.nmea gps.csv; do
  lines_exact="" lines_gps=""
  for m in lego refined gpf; do
    exact="$CMP/$m/result.json"
    [[ -f $exact && -f $CMP/$m/trajectory.tum && -f $SIM/$ref ]] || { echo "gps_acceptance: missing input for $m/$ref" >&2; exit 2; }
    o="$OUT/$m.$ref"
    if ! "$BIN" eval --config "$SIM/config.yaml" --trajectory "$CMP/$m/trajectory.tum" \
        --gps "$SIM/$ref" --out "$o" --force > "$o.log" 2>&1; then
      echo "gps_acceptance: eval of $m against $ref failed:" >&2
      tail -3 "$o.log" >&2
      exit 2
    fi
    g="$o/result.json"
    de=$(value "$exact" drift_pct) dg=$(value "$g" drift_pct) sg=$(value "$g" drift_pct_uncertainty)
    ve=$(value "$exact" vertical_drift_m) vg=$(value "$g" vertical_drift_m)
    sv=$(value "$g" vertical_drift_m_uncertainty)
    printf '  %-8s %-9s drift %.3f %% (exact %.3f) +- %.3f, vertical %.2f m (exact %.2f) +- %.2f\n' \
      "$m" "$ref" "$dg" "$de" "$sg" "$vg" "$ve" "$sv"
    check "$m $ref: drift within 0.25 points" 'a - b <= 0.25 && b - a <= 0.25' "$dg" "$de" 0
    check "$m $ref: the stated 1-sigma covers the difference" \
      '(a - b <= s) && (b - a <= s)' "$dg" "$de" "$sg"
    check "$m $ref: vertical within 1 m or within its stated 1-sigma" \
      '(a - b <= 1 && b - a <= 1) || (a - b <= s && b - a <= s)' "$vg" "$ve" "$sv"
    lines_exact+="$m $de"$'\n'
    lines_gps+="$m $dg"$'\n'
  done
  exact_rank=$(printf '%s' "$lines_exact" | ranking)
  gps_rank=$(printf '%s' "$lines_gps" | ranking)
  check "$ref: ranking $gps_rank= exact ranking $exact_rank" 'a == b' "$gps_rank" "$exact_rank" 0
done
[[ $failed -eq 0 ]] && exit 0 || exit 3
