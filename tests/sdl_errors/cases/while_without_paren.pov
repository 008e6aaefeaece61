#declare I = 0;
#while I < 1 #declare I = I + 1; #end
