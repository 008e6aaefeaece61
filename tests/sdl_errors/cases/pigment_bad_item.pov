sphere { 0, 1 pigment { sphere } }
