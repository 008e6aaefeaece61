#macro M(A)
  #local B = A;
