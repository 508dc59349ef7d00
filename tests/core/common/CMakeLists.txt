# Tests of cpp/common/.
