# Hearing: decoding (libsndfile), resampling to 44.1 kHz (libsoxr), the paper's
# pulses (KissFFT). See PULSES.md for every choice the paper leaves open.
dancevo_library(audio
  audio_file.cpp
  resampler.cpp
  band_layout.cpp
  hearing_params.cpp
  pulse_analyzer.cpp
  song_analysis.cpp
  onsets.cpp
  rhythm_analyzer.cpp
  beat_tracker.cpp)
target_link_libraries(dancevo_audio
  PUBLIC dancevo_common
  PRIVATE PkgConfig::SNDFILE PkgConfig::SOXR kissfft::kissfft-float)
