#!/usr/bin/env bash
# The paper's process figures of one run, from one command (the rendering issue's "done when"):
#   OUTDIR/fig9/frame_t01.000s.png ... frame_t15.000s.png   Fig 9: the device at 1, 3, 6, 9, 12, 15 s
#   OUTDIR/fig9_montage.png                                  the six as one 3 x 2 sheet, 1920 x 720
#   OUTDIR/stream_main/stream_tT0-T1s.png                    Figs 12a / 14a: stream display, main view
#   OUTDIR/stream_side/stream_tT0-T1s.png                    Figs 12b / 14b: the same, side view (600 x 720)
#   OUTDIR/stream_main_side.png                              the two side by side, as the paper shows them
#   OUTDIR/run.mp4                                           every saved frame, 10 frames/s (real time at
#                                                            the 0.1 s output interval)
#   OUTDIR/plots/*.png                                       Figs 11, 13, 15 (metering runs only)
# Usage: render/render_paper_figures.sh RESULTS.h5 OUTDIR [T0,T1]   (window 6,8 s by default: the paper
# gives none; a steady stretch after the bed has settled). SPUDSIM=path/to/spudsim picks the binary
# (default build/spudsim). Needs a run of at least 15 s for Fig 9. The sheets are put together by
# ffmpeg's tile and hstack filters, in 256 colours (a palette drawn from the picture itself), so the
# Fig 9 sheet stays near 200 KB.
set -euo pipefail
if [ $# -lt 2 ]; then
  sed -n '2,15p' "$0" >&2
  exit 2
fi
RESULTS=$1
OUT=$2
WINDOW=${3:-6,8}
IFS=, read -r T0 T1 <<< "$WINDOW"
STREAM=$(LC_ALL=C printf 'stream_t%06.3f-%06.3fs.png' "$T0" "$T1")   # as spudsim names it
SPUDSIM=${SPUDSIM:-$(cd "$(dirname "$0")/.." && pwd)/build/spudsim}
mkdir -p "$OUT"

"$SPUDSIM" render "$RESULTS" --out "$OUT/fig9" --preset fig9
# 640 x 360 tiles, read in name order (frame_t01 ... frame_t15).
ffmpeg -hide_banner -loglevel error -y -framerate 1 -pattern_type glob -i "$OUT/fig9/frame_t*.png" \
  -filter_complex "scale=640:-2:flags=area,tile=3x2,split[a][b];[a]palettegen=stats_mode=full[p];[b][p]paletteuse" \
  -frames:v 1 -update 1 "$OUT/fig9_montage.png"
echo "Fig 9 sheet -> $OUT/fig9_montage.png"

"$SPUDSIM" render "$RESULTS" --out "$OUT/stream_main" --stream "$WINDOW" --view main
"$SPUDSIM" render "$RESULTS" --out "$OUT/stream_side" --stream "$WINDOW" --view side --size 600x720
ffmpeg -hide_banner -loglevel error -y -i "$OUT/stream_main/$STREAM" -i "$OUT/stream_side/$STREAM" \
  -filter_complex "hstack=inputs=2,split[a][b];[a]palettegen=stats_mode=full[p];[b][p]paletteuse" \
  -frames:v 1 -update 1 "$OUT/stream_main_side.png"
echo "stream display, main and side view -> $OUT/stream_main_side.png"

"$SPUDSIM" render "$RESULTS" --video "$OUT/run.mp4" --fps 10

# The sensor series exist in metering runs only (/device); anything else just has no plots.
"$SPUDSIM" plot "$RESULTS" --out "$OUT/plots" || echo "no plots: $RESULTS is not a metering run" >&2
