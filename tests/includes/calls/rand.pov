// Calls of every rand.inc macro: several draws each, from a stream of its own.
#macro Probe_Draws(Label, Count)
  // the caller defines Probe_Draw() for one draw
  #local Txt = "";
  #for (I, 1, Count)
    #local D = Probe_Draw();
    #local Txt = concat(Txt, " ", vstr(3, D, ",", 0, 9));
  #end
  #debug concat(Label, ":", Txt, "\n")
#end
#declare St = seed(1234);
#macro Probe_Draw() Prob(0.3, St) #end Probe_Draws("Prob", 12)
#undef Probe_Draw #macro Probe_Draw() Rand_Cauchy(1, 2, St) #end Probe_Draws("Rand_Cauchy", 8)
#undef Probe_Draw #macro Probe_Draw() Rand_Student(5, St) #end Probe_Draws("Rand_Student", 8)
#undef Probe_Draw #macro Probe_Draw() Rand_Normal(2, 0.5, St) #end Probe_Draws("Rand_Normal", 8)
#undef Probe_Draw #macro Probe_Draw() Rand_Gauss(-1, 3, St) #end Probe_Draws("Rand_Gauss", 9)
#declare Probe_Spl = spline { linear_spline 0, <0, 0.1, 0>, 0.5, <0, 1, 0>, 1, <0, 0.2, 0> }
// POV-Ray's own Rand_Spline gives its value inside its loop; it parses only inside a vector
// literal, so it is probed that way
#undef Probe_Draw #macro Probe_Draw() <Rand_Spline(Probe_Spl, St), 0> #end Probe_Draws("Rand_Spline", 8)
#undef Probe_Draw #macro Probe_Draw() Rand_Gamma(2.5, 1.5, St) #end Probe_Draws("Rand_Gamma 2.5", 8)
#undef Probe_Draw #macro Probe_Draw() Rand_Gamma(1, 2, St) #end Probe_Draws("Rand_Gamma 1", 8)
#undef Probe_Draw #macro Probe_Draw() Rand_Gamma(0.6, 1, St) #end Probe_Draws("Rand_Gamma 0.6", 8)
#undef Probe_Draw #macro Probe_Draw() Rand_Beta(2, 3, St) #end Probe_Draws("Rand_Beta", 8)
#undef Probe_Draw #macro Probe_Draw() Rand_Chi_Square(4, St) #end Probe_Draws("Rand_Chi_Square", 8)
#undef Probe_Draw #macro Probe_Draw() Rand_F_Dist(3, 5, St) #end Probe_Draws("Rand_F_Dist", 8)
#undef Probe_Draw #macro Probe_Draw() Rand_Triangle(-1, 4, 0.5, St) #end Probe_Draws("Rand_Triangle", 10)
#undef Probe_Draw #macro Probe_Draw() Rand_Erlang(1.5, 3, St) #end Probe_Draws("Rand_Erlang", 8)
#undef Probe_Draw #macro Probe_Draw() Rand_Exp(2, St) #end Probe_Draws("Rand_Exp", 8)
#undef Probe_Draw #macro Probe_Draw() Rand_Lognormal(0, 0.5, St) #end Probe_Draws("Rand_Lognormal", 8)
#undef Probe_Draw #macro Probe_Draw() Rand_Pareto(3, St) #end Probe_Draws("Rand_Pareto", 8)
#undef Probe_Draw #macro Probe_Draw() Rand_Weibull(1.5, 2, St) #end Probe_Draws("Rand_Weibull", 8)
#undef Probe_Draw #macro Probe_Draw() Rand_Bernoulli(0.4, St) #end Probe_Draws("Rand_Bernoulli", 12)
#undef Probe_Draw #macro Probe_Draw() Rand_Binomial(10, 0.3, St) #end Probe_Draws("Rand_Binomial", 8)
#undef Probe_Draw #macro Probe_Draw() Rand_Geo(0.2, St) #end Probe_Draws("Rand_Geo", 8)
#undef Probe_Draw #macro Probe_Draw() Rand_Poisson(3, St) #end Probe_Draws("Rand_Poisson", 8)
#undef Probe_Draw #macro Probe_Draw() SRand(St) #end Probe_Draws("SRand", 8)
#undef Probe_Draw #macro Probe_Draw() RRand(-3, 7, St) #end Probe_Draws("RRand", 8)
#undef Probe_Draw #macro Probe_Draw() VRand(St) #end Probe_Draws("VRand", 6)
#undef Probe_Draw #macro Probe_Draw() VRand_In_Box(<-1, 0, 2>, <1, 3, 2.5>, St) #end Probe_Draws("VRand_In_Box", 6)
#undef Probe_Draw #macro Probe_Draw() VRand_In_Sphere(St) #end Probe_Draws("VRand_In_Sphere", 6)
#undef Probe_Draw #macro Probe_Draw() VRand_On_Sphere(St) #end Probe_Draws("VRand_On_Sphere", 6)
#declare Probe_Torus = torus { 1, 0.2 }
#undef Probe_Draw #macro Probe_Draw() VRand_In_Obj(Probe_Torus, St) #end Probe_Draws("VRand_In_Obj", 6)
#undef Probe_Draw #macro Probe_Draw() rand(RdmA) + 10 * rand(RdmB) + 100 * rand(RdmC) + 1000 * rand(RdmD) #end Probe_Draws("RdmA..D", 4)
Probe_V("Gauss_Next", Gauss_Next)
Probe_V("cVal", cVal)
