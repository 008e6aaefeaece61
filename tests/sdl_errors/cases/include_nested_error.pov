#include "inc_outer.inc"
