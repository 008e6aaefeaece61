union { sphere { 0, 1 } 1 }
