#declare Inner = 2;
sphere { 0, }
