#declare A = 1;
#include "no_such_file_here.inc"
