#macro Inner(X)
  #local Y = X / "s";
  Y
#end
#macro Outer(X) Inner(X) #end
#declare A = Outer(1);
