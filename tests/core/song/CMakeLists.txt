# Tests of cpp/song/.
