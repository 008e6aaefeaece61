#if ("yes")
#end
