#include "../unit/catchMain.C"
