#macro Two(A, B) A + B #end
#declare C = Two(1, 2, 3);
