// User functions called from SDL: parameters, built-ins inside, composition.
#declare F1 = function(a, b) { a * b + 1 }
#declare F2 = function(x) { sin(x) * cos(x) }
#declare F3 = function { x * x + y * 2 - z }
#declare F4 = function(a) { F1(a, a) + 2 }
#declare F5 = function(a, b, c) { select(a, b, c) }
#declare F6 = function(a) { abs(a) + floor(a) + ceil(a) + min(a, 1) + max(a, -1) + mod(a, 0.7) }
#declare F7 = function(a, b) { pow(a, b) + sqrt(a) + exp(-b) + ln(a + 1) + atan2(a, b) }
#declare F8 = function(x) { (x < 0.5) * 10 + (x >= 0.5) * 20 + (x = 1) }
#macro P(Name, V) #debug concat(Name, " = ", str(V, 0, 8), "\n") #end
P("F1(2, 3)", F1(2, 3))
P("F1(-1.5, 4)", F1(-1.5, 4))
P("F2(0.3)", F2(0.3))
P("F2(2)", F2(2))
P("F3(1, 2, 3)", F3(1, 2, 3))
P("F3(0.5, -1, 0)", F3(0.5, -1, 0))
P("F4(3)", F4(3))
P("F5(-1, 5, 6)", F5(-1, 5, 6))
P("F5(1, 5, 6)", F5(1, 5, 6))
P("F6(-2.3)", F6(-2.3))
P("F6(1.7)", F6(1.7))
P("F7(2, 3)", F7(2, 3))
P("F7(0.25, 0.5)", F7(0.25, 0.5))
P("F8(0.2)", F8(0.2))
P("F8(1)", F8(1))
#declare Acc = 0;
#for (I, 0, 20) #declare Acc = Acc + F2(I / 10); #end
P("sum F2", Acc)
