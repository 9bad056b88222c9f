#!/usr/bin/env bash
# Widens the bundled models to both Bandai-Namco capture sets (dataset 2's 7 styles and dataset
# 1's 13: the style palette), one core, resumable: run it again after an interruption and each
# step continues from WORK's checkpoints (a finished model in OUT is not trained again).
# Every network is normalised by the bundle's statistics (--stats-from), so the fine-tuned ones
# start where the bundle's are; windows are drawn with --style-balance 0.5 so that dataset 1's
# 109 clips are seen (about a quarter of the draws) beside dataset 2's 2640.
#
#   scripts/train_palette.sh CACHE WORK OUT [TRANSFER_STEPS [TRANSFER_ARGS...]]
# CACHE: built by `motionstyle-train cache --data DATASET2,DATASET1 --out CACHE` (README).
set -euo pipefail
cache=$1 work=$2 out=$3 transfer_steps=${4:-7000}
extra=("${@:5}")  # More transfer-net options (run 3 added --classifier-weight 0.05).
here=$(cd "$(dirname "$0")/.." && pwd)
train=${MOTIONSTYLE_TRAIN:-$here/build/core/motionstyle-train}
bundle=$here/models/default
common=(--cache "$cache" --work "$work" --out "$out" --threads 1 --stats-from "$bundle" --style-balance 0.5)
mkdir -p "$work" "$out"

# The judge: every style of both sets, from scratch (its classes are new).
[ -f "$out/style_classifier.ckpt" ] || "$train" style_classifier "${common[@]}" --steps 6000
# f_delta and the manifold: the bundle's, fine-tuned where the new contents need them.
[ -f "$out/contact_net.ckpt" ] || "$train" contact_net "${common[@]}" --steps 1500 --lr 3e-4 \
  --init "$bundle/contact_net.ckpt"
[ -f "$out/manifold.ckpt" ] || "$train" manifold "${common[@]}" --steps 3000 --lr 2e-4 \
  --init "$bundle/manifold.ckpt"
# The transfer net against those three, frozen, with the bundle's recipe (MODEL_CARD.md), from
# the bundle's at a lower rate (3e-4 unlearnt dataset 2's active), and 70% of its style clips of
# a style the content was taken in, so that the posture loss has a target (--paired-style).
"$train" transfer_net "${common[@]}" --steps "$transfer_steps" --lr 2e-4 --init "$bundle/transfer_net.ckpt" \
  --posture-weight 8 --bounce-from-style --sway-from-style --timing-weight 4 --timing-bounce-weight 1 \
  --timing-owns-rhythm --autocast-bf16 --paired-style 0.7 --checkpoint-every 250 ${extra[@]+"${extra[@]}"}
