#include "inc_arity.inc"
