#declare Outer = 1;
#include "inc_inner.inc"
