box { 0 }
