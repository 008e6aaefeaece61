#undef 1
