sphere { 0 }
