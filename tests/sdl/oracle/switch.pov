#macro T(V)
#switch (V)
  #case (1) #debug "one " 
  #case (2) #debug "two " #break
  #range (3, 5) #debug "three-five "
  #case (4) #debug "four "
  #break
  #else #debug "other "
#end
#debug "\n"
#end
T(1) T(2) T(3) T(4) T(6) T(0)
#switch (2) #case (1) #debug "a" #break #case (2) #switch (5) #case (5) #debug "inner" #break #end #debug "-outer" #break #end
#debug "\n"
