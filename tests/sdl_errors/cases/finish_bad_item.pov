sphere { 0, 1 finish { ambient 0.1 rgb 1 } }
