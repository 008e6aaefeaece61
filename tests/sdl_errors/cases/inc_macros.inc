#macro Bad_Add(P)
  #local Q = P + Missing_Name;
  Q
#end
