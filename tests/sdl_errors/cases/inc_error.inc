// an include with an error on its third line
#declare X = 1;
#declare Y = X * ;
