sphere { 0, 1 rotate "a" }
