#for (I, 0, 2, 1, 3)
#end
