#macro F(A, B) #local C = A * B; C #end
#declare N = F(2, 3);
#debug concat(str(N, 0, 2), "\n")
#macro R(D) #if (D > 0) R(D - 1) #end #end
R(4)
