#!/bin/sh
# Make the codec test files in this folder from one 1.5 s synthetic reference signal
# (see README.md for the formula and make_reference.py for the code).
# Needs: Debian's /usr/bin/python3 with numpy, flac, oggenc (vorbis-tools), lame.
# Deterministic: running it again writes the same bytes.
set -eu

here=$(cd "$(dirname "$0")" && pwd)
cd "$here"

/usr/bin/python3 make_reference.py .

# Lossless and lossy encodings of the 44.1 kHz stereo signal.
flac --silent --force --best -o ref_44100_stereo.flac ref_44100_stereo_s16.wav
# A fixed serial number: oggenc otherwise picks a random one, and the file would change.
oggenc --quiet --quality 6 --serial 1 -o ref_44100_stereo.ogg ref_44100_stereo_s16.wav
lame --quiet -b 192 --cbr ref_44100_stereo_s16.wav ref_44100_stereo.mp3

# Another rate and channel count; the 16-bit WAV was only the input.
flac --silent --force --best -o ref_48000_mono.flac ref_48000_mono_s16.wav
rm ref_48000_mono_s16.wav

# Bad files (random.mp3, nosamples.wav and notaudio.ogg come from make_reference.py).
: >empty.mp3
head -c 600 ref_44100_stereo.mp3 >truncated.mp3
size=$(wc -c <ref_44100_stereo.mp3)
head -c $((size / 2)) ref_44100_stereo.mp3 >truncated_half.mp3
size=$(wc -c <ref_44100_stereo.flac)
head -c $((size / 2)) ref_44100_stereo.flac >truncated.flac

ls -l
