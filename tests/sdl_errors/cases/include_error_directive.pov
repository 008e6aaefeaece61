#declare Level = 2;
#include "inc_check.inc"
