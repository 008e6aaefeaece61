#macro M(A, B, C) A #end
#declare D = M(1, 2);
