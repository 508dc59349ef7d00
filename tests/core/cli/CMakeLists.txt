# Tests of cpp/cli/.
