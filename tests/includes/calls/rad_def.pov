// Rad_Settings of every preset: each is parsed into a radiosity block (its #debug line shows
// which preset was chosen); the settings themselves are compared by rendering in the image.
#for (Probe_N, 0, 10)
  #declare Probe_Rad = 1;
  global_settings { radiosity { Rad_Settings(Probe_N, off, off) } }
#end
global_settings { radiosity { Rad_Settings(Radiosity_Fast, on, off) } }
