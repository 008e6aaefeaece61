#declare F = function(a, b) { a * b + sin(a) }
#declare G = F(1, 2) + vlength(vcross(x, y)) + vdot(x, y);
#declare R = seed(42); #declare Q = rand(R);
#declare M = mod(7, 3) + div(7, 2) + pow(2, 10) + select(-1, 1, 2) + (1 < 2 ? 3 : 4);
#declare C = rgbft <1, 0.5, 0.2, 0.1, 0>; #declare Cr = C.red + C.filter;
