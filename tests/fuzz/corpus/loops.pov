#declare I = 0;
#while (I < 5) sphere { <I, 0, 0>, 0.5 } #declare I = I + 1; #end
#for (J, 1, 3, 0.5) #declare K = J; #end
#switch (2) #case (1) #debug "a" #break #range (2, 3) #debug "b" #break #else #debug "c" #end
