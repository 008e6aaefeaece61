// #if/#elseif/#else, #ifdef/#ifndef, #switch/#case/#range/#break, #while, #for, #undef, scoping.
#macro Classify(V)
  #switch (V)
    #case (0) #debug "zero\n" #break
    #case (1) #case (2) #debug "one or two\n" #break
    #range (3, 5) #debug "three to five\n" #break
    #range (6, 10) #debug "six to ten (falls)\n"
    #case (99) #debug "after fall\n" #break
    #else #debug "other\n"
  #end
#end
Classify(0) Classify(1) Classify(2) Classify(4) Classify(5) Classify(7) Classify(99) Classify(-1) Classify(5.5)
#for (I, 1, 4) #debug concat("for ", str(I, 0, 0), "\n") #end
#for (I, 10, 0, -2.5) #debug concat("down ", str(I, 0, 1), "\n") #end
#for (I, 0, 1, 0.25) #debug concat("quarter ", str(I, 0, 2), "\n") #end
#for (I, 3, 1) #debug "never\n" #end
#debug concat("after for I = ", str(I, 0, 2), "\n")
#declare N = 0;
#while (N < 100) #declare N = N * 2 + 1; #end
#debug concat("while N = ", str(N, 0, 0), "\n")
#declare K = 0;
#while (K < 3)
  #declare J = 0;
  #while (J < 2) #debug concat("(", str(K, 0, 0), ",", str(J, 0, 0), ")") #declare J = J + 1; #end
  #declare K = K + 1;
#end
#debug "\n"
#macro Sign(V) #if (V < 0) -1 #elseif (V = 0) 0 #else 1 #end #end
#debug concat("signs ", str(Sign(-3), 0, 0), str(Sign(0), 0, 0), str(Sign(8), 0, 0), "\n")
#if (0) #debug "no\n" #elseif (0) #debug "no\n" #elseif (1) #debug "third branch\n" #else #debug "no\n" #end
#if (1) #if (0) #debug "no\n" #else #debug "nested else\n" #end #end
#if (0) #if (1) #debug "never\n" #end #debug "never\n" #else #debug "outer else\n" #end
#declare D = 1;
#ifdef (D) #debug "D defined\n" #end
#undef D
#ifndef (D) #debug "D undefined after #undef\n" #end
#ifdef (D) #debug "wrong\n" #else #debug "ifdef else\n" #end
#declare D = 2;
#debug concat("redeclared D = ", str(D, 0, 0), "\n")
#local L = 3;
#debug concat("top-level local L = ", str(L, 0, 0), "\n")
#include "probe_scope.inc"
#debug concat("IncGlobal = ", str(IncGlobal, 0, 0), " defined(IncLocal) = ", str(defined(IncLocal), 0, 0), "\n")
#debug concat("L after include = ", str(L, 0, 0), "\n")
#declare Cnt = 0;
#while (1) #declare Cnt = Cnt + 1; #if (Cnt >= 4) #break #end #end
#debug concat("break from while Cnt = ", str(Cnt, 0, 0), "\n")
#for (I, 1, 10) #if (I = 3) #break #end #debug concat("for-break ", str(I, 0, 0), "\n") #end
#declare V = 3;
#switch (V) #case (3) #debug "switch nested: " #switch (V * 2) #case (6) #debug "six\n" #break #end #break #end
#if (version >= 3.7) #debug "version >= 3.7\n" #end
#version 3.6;
#debug concat("version now ", str(version, 0, 1), "\n")
#version 3.7;
#debug concat("version back ", str(version, 0, 1), "\n")
