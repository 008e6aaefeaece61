#if (Level > 1)
  #error "level too high"
#end
