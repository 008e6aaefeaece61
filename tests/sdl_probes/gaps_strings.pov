// str() of a huge number, and datetime.
#macro S(Name, Text) #debug concat(Name, " = [", Text, "]\n") #end
S("str(1e300*1e10, 0, 1)", str(1e300*10, 0, 1))
S("datetime(0, \"%Y-%m-%d\")", datetime(0, "%Y-%m-%d"))
S("datetime(86400.5, \"%H:%M:%S\")", datetime(86400.5, "%H:%M:%S"))
