// Macros: parameters by reference and by value, recursion, returned values, locals.
#macro Inc(V) #declare V = V + 1; #end
#declare A = 1;
Inc(A)
#debug concat("by reference: A = ", str(A, 0, 0), "\n")
#declare B = 5;
Inc(B + 0)
#debug concat("expression argument leaves B = ", str(B, 0, 0), "\n")
#macro Fact(N) #if (N <= 1) 1 #else N * Fact(N - 1) #end #end
#debug concat("Fact(5) = ", str(Fact(5), 0, 0), "\n")
#debug concat("Fact(10) = ", str(Fact(10), 0, 0), "\n")
#macro Fib(N) #if (N < 2) N #else (Fib(N - 1) + Fib(N - 2)) #end #end
#debug concat("Fib(12) = ", str(Fib(12), 0, 0), "\n")
#macro Sq(X) (X * X) #end
#debug concat("Sq(3) + 1 = ", str(Sq(3) + 1, 0, 0), "\n")
#debug concat("2 * Sq(1 + 2) = ", str(2 * Sq(1 + 2), 0, 0), "\n")
#macro Vec(X) <X, 2 * X, 3 * X> #end
#debug concat("Vec(1.5) = ", vstr(3, Vec(1.5), ",", 0, 2), "\n")
#macro Greeting(Name) concat("hello ", Name) #end
#debug concat(Greeting("world"), "\n")
#macro LocalOnly() #local Hidden = 7; Hidden #end
#declare R = LocalOnly();
#debug concat("LocalOnly() = ", str(R, 0, 0), " defined(Hidden) = ", str(defined(Hidden), 0, 0), "\n")
#declare G = 10;
#macro ShadowG() #local G = 20; G #end
#debug concat("ShadowG() = ", str(ShadowG(), 0, 0), " G = ", str(G, 0, 0), "\n")
#macro SetGlobal() #declare NewGlobal = 33; #end
SetGlobal()
#debug concat("NewGlobal = ", str(NewGlobal, 0, 0), "\n")
#macro ChangeG() #declare G = G * 2; #end
ChangeG()
#debug concat("G after ChangeG = ", str(G, 0, 0), "\n")
#macro Swap(P, Q) #local T = P; #declare P = Q; #declare Q = T; #end
#declare S1 = 1; #declare S2 = 2;
Swap(S1, S2)
#debug concat("Swap: ", str(S1, 0, 0), " ", str(S2, 0, 0), "\n")
#macro Count(N) #if (N > 0) #debug concat(str(N, 0, 0), " ") Count(N - 1) #else #debug "liftoff\n" #end #end
Count(5)
#macro Sum3(A, B, C) (A + B + C) #end
#debug concat("Sum3 = ", str(Sum3(1, 2, 3), 0, 0), "\n")
#macro ArrFill(Arr) #local I = 0; #while (I < dimension_size(Arr, 1)) #declare Arr[I] = I * I; #local I = I + 1; #end #end
#declare Squares = array[5];
ArrFill(Squares)
#debug concat("Squares[4] = ", str(Squares[4], 0, 0), "\n")
#macro Depth(N) #if (N > 0) Depth(N - 1) #else 0 #end #end
#debug concat("Depth(50) = ", str(Depth(50), 0, 0), "\n")
#macro MakeSphere(R) sphere { 0, R } #end
#declare O = MakeSphere(2)
#debug concat("max_extent(MakeSphere(2)).x = ", str(max_extent(O).x, 0, 3), "\n")
#macro Inner(X) (X + 100) #end
#macro Outer(X) Inner(X * 2) #end
#debug concat("Outer(1) = ", str(Outer(1), 0, 0), "\n")
#declare Arg = 5;
#macro ModifyParam(P) #local P = 99; P #end
#debug concat("ModifyParam(Arg) = ", str(ModifyParam(Arg), 0, 0), " Arg = ", str(Arg, 0, 0), "\n")
