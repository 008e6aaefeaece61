#include "inc_macros.inc"
#declare A = 1;
#declare B = Bad_Add(A);
