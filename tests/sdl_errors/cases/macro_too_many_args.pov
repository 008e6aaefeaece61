#macro M(A) A #end
#declare B = M(1, 2);
