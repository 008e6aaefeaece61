// An array element that is itself an array, passed to dimension_size; defined() of an element.
#declare Nested = array[2] {array[2] {1, 2}, array[3] {3, 4, 5}};
#debug concat("Nested[1][2] = ", str(Nested[1][2], 0, 0), " inner size ", str(dimension_size(Nested[1], 1), 0, 0), "\n")
#declare E = array[4];
#declare E[3] = 7;
#debug concat("defined(E[3]) ", str(defined(E[3]), 0, 0), "\n")
