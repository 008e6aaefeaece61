// SunPos for several dates, times and places (including zone shifts across midnight).
#declare Probe_Cases = array[6][8] {
  { 2024, 6, 21, 12, 0, 15, 52.5, 13.4 },
  { 2001, 12, 1, 8, 30, -75, 40.7, -74 },
  { 1999, 3, 10, 23, 45, 120, -33.9, 151.2 },
  { 2010, 9, 23, 0, 15, 60, 10, 20 },
  { 2030, 1, 1, 17, 0, -120, 64, -150 },
  { 2020, 2, 29, 6, 0, 0, 0, 0 }
}
#for (I, 0, 5)
  #local P = SunPos(Probe_Cases[I][0], Probe_Cases[I][1], Probe_Cases[I][2], Probe_Cases[I][3],
                    Probe_Cases[I][4], Probe_Cases[I][5], Probe_Cases[I][6], Probe_Cases[I][7]);
  Probe_V(concat("SunPos ", str(I, 0, 0)), P)
  Probe_V(concat("Al Az ", str(I, 0, 0)), <Al, Az>)
  Probe_V(concat("SolarPosition ", str(I, 0, 0)), SolarPosition)
#end
