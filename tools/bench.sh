#!/usr/bin/env bash
# Benchmarks, as medians of 5 runs. The song is a 4-minute cut of the shared
# chipdisko.ogg (looped), encoded as MP3 (192 kbps) and FLAC into build/bench/.
# Usage: tools/bench.sh [benchmark name filter, e.g. audio]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/tools/install-deps.sh" sox libsox-fmt-all lame flac
"$root/tools/build.sh" > /dev/null
songs=$root/build/bench
mkdir -p "$songs"
source_song=$root/../shared/media/supertux_chipdisko.ogg
if [[ ! -f $songs/song_4min.mp3 ]]; then
  [[ -f $source_song ]] || { echo "needs $source_song (the shared media)"; exit 1; }
  sox "$source_song" "$source_song" "$songs/long.wav" trim 0 240
  lame --quiet -b 192 "$songs/long.wav" "$songs/song_4min.mp3"
  flac --silent --force "$songs/long.wav" -o "$songs/song_4min.flac"
  rm "$songs/long.wav"
fi
export DANCEVO_BENCH_SONG=$songs/song_4min.mp3 DANCEVO_BENCH_FLAC=$songs/song_4min.flac
for bench in "$root"/build/tests/bench/*_bench; do
  [[ -z ${1:-} || $(basename "$bench") == *$1* ]] || continue
  echo "== $(basename "$bench")"
  "$bench" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true 2>&1 |
    grep -E '_median|^Run on|CPU' || true
done
# Blender-side: baking a 4-minute dance onto other rigs (the script prints its own table of medians).
if [[ -z ${1:-} || blender_bake_bench == *$1* ]] && command -v blender > /dev/null; then
  echo "== blender_bake_bench"
  blender -b --factory-startup --python-exit-code 1 --python "$root/tests/bench/blender_bake_bench.py" \
    -- --addon-dir "${DANCEVO_BUILD_DIR:-$root/build}/addon" 2>&1 |
    sed -n '/ fps: dancer /,$p' | grep -v '^Blender quit$'
fi
# Blender-side: a breeding click over 1, 4, 10 and 30 minutes of song (issue 14: linear in the song).
if [[ -z ${1:-} || blender_breed_scaling_bench == *$1* ]] && command -v blender > /dev/null; then
  echo "== blender_breed_scaling_bench"
  blender -b --factory-startup --python-exit-code 1 --python "$root/tests/bench/blender_breed_scaling_bench.py" \
    -- --addon-dir "${DANCEVO_BUILD_DIR:-$root/build}/addon" 2>&1 |
    sed -n '/ fps, 5 rigs/,$p' | grep -v '^Blender quit$'
fi
