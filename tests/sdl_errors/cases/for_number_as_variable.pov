#for (1, 0, 2)
#end
