#!/usr/bin/env bash
# Development aid, not a CI stage: plans every image of ../shared/data with the gripper of its
# folder (../shared/tools/graspeval/params.tsv) and has the independent checker judge each
# returned grasp by its batch rules: the same folder's gripper, and each photo's polarity from
# the index.tsv beside it. Checking one image at a time with `graspeval check` and no
# --invert takes the Cornell crops' bright background for the object ("the whole image is
# foreground", exit 2), and the default 160/24/12 px gripper misjudges Kimia-99 and Cornell.
#
#   scripts/graspeval-shared.sh [SHARED_DIR] [OUT_DIR]   (defaults ../shared, build/graspeval)
#   QUADGRASP_PLAN_OPTIONS='--weights 0.3,0.4,0.3 --bound 0.75' scripts/graspeval-shared.sh
#
# Writes OUT_DIR/plans.jsonl (quadgrasp batch --jsonl), OUT_DIR/checks.tsv and
# OUT_DIR/cornell.tsv, prints graspeval's per-folder table and the Cornell rectangle metric.
# QUADGRASP_PLAN_OPTIONS (unquoted words) go to every batch: how the cost was tuned
# (docs/algorithm.md). GRASPEVAL_ORACLE names the exhaustive search's results, for the
# "validity where a grasp exists" column (once, about 12 minutes on one core here:
# graspeval.py batch-optimum DIRS... --params params.tsv --out build/oracle.tsv). Needs the host build ($HOST_BUILD_DIR) and Debian's python3-numpy and
# python3-scipy.
set -eu
. scripts/lib.sh
shared=${1:-../shared}
out=${2:-$HOST_BUILD_DIR/graspeval}
program="$HOST_BUILD_DIR/apps/quadgrasp/quadgrasp"
checker="$shared/tools/graspeval/graspeval.py"
params="$shared/tools/graspeval/params.tsv"
[ -x "$program" ] || { echo "error: $program was not built (the host build)" >&2; exit 1; }
[ -f "$checker" ] || { echo "error: no checker at $checker" >&2; exit 1; }
mkdir -p "$out"
: > "$out/plans.jsonl"

tail -n +2 "$params" | while IFS=$'\t' read -r folder opening width depth mu; do
  images=$(find "$shared/data/$folder" -name '*.pgm' | sort)
  [ -n "$images" ] || continue
  # Exit 1 (some image without a grasp) is an answer here, not a failure.
  # shellcheck disable=SC2086
  "$program" batch $images --jsonl "$out/$folder.jsonl" ${QUADGRASP_PLAN_OPTIONS:-} --max-opening "$opening" \
    --finger-width "$width" --finger-depth "$depth" > "$out/$folder.batch.txt" 2>&1 || [ $? = 1 ]
  echo "$folder (gripper $opening/$width/$depth px, mu $mu): $(head -1 "$out/$folder.batch.txt")"
  cat "$out/$folder.jsonl" >> "$out/plans.jsonl"
done
/usr/bin/python3 "$checker" batch-check "$out/plans.jsonl" --params "$params" \
  ${GRASPEVAL_ORACLE:+--oracle "$GRASPEVAL_ORACLE"} --out "$out/checks.tsv"
/usr/bin/python3 "$checker" summarize "$out/checks.tsv" --title "quadgrasp on $shared/data"
/usr/bin/python3 "$checker" cornell-score "$out/plans.jsonl" --params "$params" --out "$out/cornell.tsv"
