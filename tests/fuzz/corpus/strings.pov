#declare S = concat("ab", str(pi, 0, 5), chr(65), substr("hello", 2, 3));
#debug concat(strupr(S), strlwr("XY"), vstr(3, <1,2,3>, ", ", 0, 1), "\n")
#declare L = strlen(S) + asc("A") + val("1.5");
#if (S = "x") #error "no" #end
