#include "../unit/testCase.C"
