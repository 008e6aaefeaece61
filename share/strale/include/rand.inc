// Strale's rand.inc: the same identifiers and values as POV-Ray 3.7's rand.inc.
// Random numbers of many distributions, all drawn from rand() streams in a fixed order so
// that a scene gets the same numbers as with POV-Ray.
#ifndef (RAND_INC_TEMP)
#declare RAND_INC_TEMP = version;
#version 3.5;
#ifdef (View_POV_Include_Stack)
  #debug "including rand.inc\n"
#end
#include "consts.inc"

// Four ready streams for scenes that need independent sequences.
#declare RdmA = seed(574647);
#declare RdmB = seed(324879);
#declare RdmC = seed(296735);
#declare RdmD = seed(978452);

// Prob(P, Stream): true with probability P.
#macro Prob(P, RS) (rand(RS) < P) #end

// ---- Continuous distributions.

// Rand_Cauchy(Mu, Sigma, Stream): Cauchy (Lorentz) distribution, by inverting its CDF.
#macro Rand_Cauchy(Mu, Sigma, Stream) (Sigma * tan(pi * (rand(Stream) - 0.5)) + Mu) #end

// Rand_Student(N, Stream): Student's t with N degrees of freedom.
#macro Rand_Student(N, Stream)
  (Rand_Gauss(0, 1, Stream) / sqrt(Rand_Chi_Square(N, Stream) / N))
#end

// Rand_Normal(Mu, Sigma, Stream): normal distribution by the ratio-of-uniforms method
// (Kinderman and Monahan): draw U, V until the point falls under the bell.
#macro Rand_Normal(Mu, Sigma, Stream)
  #local Scale = 4 * exp(-0.5) / sqrt(2);
  #local Done = false;
  #while (!Done)
    #local U = rand(Stream);
    #local V = Scale * (rand(Stream) - 0.5) / U;
    #local Done = (V * V / 4 <= -ln(U));
  #end
  (Mu + (V * Sigma))
#end

// Rand_Gauss(Mu, Sigma, Stream): normal distribution by the Box-Muller transform; each pair of
// draws gives two values, the second kept in Gauss_Next for the following call.
#declare Gauss_Next = false;
#macro Rand_Gauss(Mu, Sigma, Stream)
  #local Value = Gauss_Next;
  #declare Gauss_Next = false;
  #if (!Value)
    #local Angle = rand(Stream) * 2 * pi;
    #local Radius = sqrt(-2 * ln(1 - rand(Stream)));
    #local Value = cos(Angle) * Radius;
    #declare Gauss_Next = sin(Angle) * Radius;
  #end
  (Mu + (Value * Sigma))
#end

// Rand_Spline(Spline, Stream): a value in [0, 1] distributed as the .y of Spline (whose .y
// should stay within [0, 1]), by rejection. The last candidate stays in cVal, as in POV-Ray.
#macro Rand_Spline(Spl, Stream)
  #local Accepted = false;
  #while (!Accepted)
    #declare cVal = rand(Stream);
    #local Accepted = (Spl(cVal).y >= rand(Stream));
  #end
  (cVal)
#end

// Rand_Gamma(Alpha, Beta, Stream): gamma distribution of shape Alpha and scale Beta.
// Alpha > 1: Cheng's rejection method; Alpha = 1: exponential; Alpha < 1: Ahrens and
// Dieter's GS method.
#macro Rand_Gamma(Alpha, Beta, Stream)
  #if (Alpha <= 0 | Beta <= 0)
    #error "Alpha and Beta should be bigger than 0"
  #end
  #if (Alpha > 1)
    #local A_Inv = sqrt(2 * Alpha - 1);
    #local B_Term = Alpha - ln(4);
    #local C_Term = Alpha + A_Inv;
    #local Done = false;
    #while (!Done)
      #local U1 = rand(Stream);
      #local U2 = rand(Stream);
      #local V = ln(U1 / (1 - U1)) / A_Inv;
      #local Candidate = Alpha * exp(V);
      #local Z = U1 * U1 * U2;
      #local R = B_Term + C_Term * V - Candidate;
      #if (R + (1 + ln(4.5)) - 4.5 * Z >= 0 | R >= ln(Z))
        #local Done = true;
        #local Result = Candidate;
      #end
    #end
  #end
  #if (Alpha = 1)
    #local U = rand(Stream);
    #while (U <= 1e-7) #local U = rand(Stream); #end
    #local Result = -ln(U);
  #end
  #if (Alpha > 0 & Alpha < 1)
    #local Done = false;
    #while (!Done)
      #local U = rand(Stream);
      #local B_Term = (e + Alpha) / e;
      #local P = B_Term * U;
      #if (P <= 1)
        #local Candidate = pow(P, (1 / Alpha));
      #else
        #local Candidate = -ln((B_Term - P) / Alpha);
      #end
      #local U1 = rand(Stream);
      #local Rejected = (((P <= 1) & (U1 > exp(-Candidate))) | ((P > 1) & (U1 > pow(Candidate, Alpha - 1))));
      #if (!Rejected)
        #local Result = Candidate;
        #local Done = true;
      #end
    #end
  #end
  #local Scaled = Beta * Result;
  Scaled
#end

// Rand_Beta(Alpha, Beta, Stream): beta distribution, as G1 / (G1 + G2) of two gammas.
#macro Rand_Beta(Alpha, Beta, Stream)
  #if (Alpha <= 0 | Beta <= 0)
    #error "Alpha and Beta should be bigger than 0"
  #end
  #local G1 = Rand_Gamma(Alpha, 1, Stream);
  #if (G1 = 0)
    #local Result = 0;
  #else
    #local Result = (G1 / (G1 + Rand_Gamma(Beta, 1, Stream)));
  #end
  (Result)
#end

// Rand_Chi_Square(N, Stream): chi-square with int(N) degrees of freedom; as in POV-Ray's file
// it is drawn as Rand_Gamma(2, N / 2).
#macro Rand_Chi_Square(N, Stream) (Rand_Gamma(2, 0.5 * int(N), Stream)) #end

// Rand_F_Dist(N, M, Stream): F distribution from two chi-square draws (M's first).
#macro Rand_F_Dist(N, M, Stream)
  #local Chi_M = Rand_Chi_Square(M, Stream);
  #local Chi_N = Rand_Chi_Square(N, Stream);
  #local Result = (M * Chi_M) / (N * Chi_N);
  (Result)
#end

// Rand_Triangle(Min, Max, Mode, Stream): triangular distribution, by inverting its CDF.
#macro Rand_Triangle(Min, Max, Mode, Stream)
  #local Span = Max - Min;
  #local U = rand(Stream);
  #if (U <= (Mode - Min) / Span)
    #local Result = Min + sqrt((Mode - Min) * Span * U);
  #else
    #local Result = Max - sqrt((Max - Mode) * Span * (1 - U));
  #end
  (Result)
#end

// Rand_Erlang(Mu, K, Stream): Erlang distribution, the sum of K exponentials of mean Mu.
#macro Rand_Erlang(Mu, K, Stream)
  #local Product = 1;
  #local Count = 0;
  #while (Count < K)
    #local Product = Product * rand(Stream);
    #local Count = Count + 1;
  #end
  (-Mu * ln(Product))
#end

// Exponential, lognormal, Pareto and Weibull distributions by inversion.
#macro Rand_Exp(Lambda, Stream) (-ln(rand(Stream)) / Lambda) #end
#macro Rand_Lognormal(Mu, Sigma, Stream) (exp(Rand_Gauss(Mu, Sigma, Stream))) #end
#macro Rand_Pareto(Alpha, Stream) (1 / pow(rand(Stream), (1 / Alpha))) #end
#macro Rand_Weibull(Alpha, Beta, Stream) (Alpha * pow(-ln(rand(Stream)), (1 / Beta))) #end

// ---- Discrete distributions.

// Rand_Bernoulli(P, Stream): true with probability P (the draw is compared with <=).
#macro Rand_Bernoulli(P, Stream) (P >= rand(Stream) ? true : false) #end

// Rand_Binomial(N, P, Stream): successes among int(N) Bernoulli trials.
#macro Rand_Binomial(N, P, Stream)
  #local Successes = 0;
  #local Trials = int(N);
  #local Count = 0;
  #while (Count < Trials)
    #if (rand(Stream) <= P) #local Successes = Successes + 1; #end
    #local Count = Count + 1;
  #end
  (Successes)
#end

// Rand_Geo(P, Stream): geometric distribution, failures before the first success.
#macro Rand_Geo(P, Stream) (floor(ln(rand(Stream)) / ln(1 - P))) #end

// Rand_Poisson(Mu, Stream): Poisson distribution by multiplying uniforms until the product
// falls below exp(-Mu) (Knuth); the count is 1 more than usual as in POV-Ray's file, and it
// gives up after 100000 draws.
#macro Rand_Poisson(Mu, Stream)
  #local Limit = exp(-Mu);
  #local Count = 0;
  #local Product = 1;
  #while (Product > Limit)
    #local Product = Product * rand(Stream);
    #local Count = Count + 1;
    #if (Count > 100000) #local Product = Limit; #end
  #end
  (Count)
#end

// ---- Uniform numbers and points.
#macro SRand(RS) (rand(RS) * 2 - 1) #end
#macro RRand(Min, Max, RS) (rand(RS) * (Max - Min) + Min) #end
#macro VRand(RS) <rand(RS), rand(RS), rand(RS)> #end
#macro VRand_In_Box(Mn, Mx, RS) (<rand(RS), rand(RS), rand(RS)> * (Mx - Mn) + Mn) #end

// Points uniform in the unit ball and on the unit sphere (cube-root radius, uniform cos(phi)).
#macro VRand_In_Sphere(Stream)
  #local Radius = pow(rand(Stream), 1 / 3);
  #local Theta = 2 * pi * rand(Stream);
  #local Phi = acos(2 * rand(Stream) - 1);
  (Radius * <cos(Theta) * sin(Phi), sin(Theta) * sin(Phi), cos(Phi)>)
#end
#macro VRand_On_Sphere(Stream)
  #local Theta = 2 * pi * rand(Stream);
  #local Phi = acos(2 * rand(Stream) - 1);
  (<cos(Theta) * sin(Phi), sin(Theta) * sin(Phi), cos(Phi)>)
#end

// VRand_In_Obj(Object, Stream): a point inside a solid, by rejection from its bounding box
// (after 1000 misses the last point is returned anyway).
#macro VRand_In_Obj(Obj, RS)
  #local Low = min_extent(Obj);
  #local High = max_extent(Obj);
  #local Point = VRand_In_Box(Low, High, RS);
  #local Tries = 0;
  #while (inside(Obj, Point) = 0 & Tries < 1000)
    #local Point = VRand_In_Box(Low, High, RS);
    #local Tries = Tries + 1;
  #end
  (Point)
#end

#version RAND_INC_TEMP;
#end
