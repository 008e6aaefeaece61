#declare A = 1;
#foo 3
