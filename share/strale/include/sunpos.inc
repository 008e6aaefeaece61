// Strale's sunpos.inc: the same identifiers and values as POV-Ray 3.7's sunpos.inc.
// SunPos: where the sun stands for a date, local time and place (after Paul Schlyter's
// simplified solar ephemeris, "How to compute planetary positions").
#ifndef (SunPos_Inc_Temp)
#declare SunPos_Inc_Temp = version;
#version 3.5;

// SunPos(Year, Month, Day, Hour, Minute, ZoneMeridian, Latitude, Longitude): the direction
// of the sun as a point 1e9 units away (+z north, +y up), for a local time in the zone whose
// meridian is ZoneMeridian degrees (east positive, so UT+1 is 15). Also sets the globals
// Al (altitude), Az (azimuth, from north through east) and SolarPosition.
#macro SunPos(Year, Month, Day, Hour, Minute, Lstm, LAT, LONG)
  #if (abs(LONG - Lstm) > 30)
    #debug "\nREMARK: \nLongitude differs by more than 30 degrees from timezone meridian.\n"
    #debug concat("Local timezone meridian is:", str(Lstm, 5, 0), "\n")
    #debug concat("Longitude is:", str(LONG, 5, 0), "\n")
  #end
  // universal time, moving to the neighbouring day when the zone shift crosses midnight
  #local Day_Of = Day;
  #local Universal = Hour + (Minute / 60) - Lstm / 15;
  #if (Universal < 0) #local Day_Of = Day_Of - 1; #local Universal = 24 + Universal; #end
  #if (Universal > 24) #local Day_Of = Day_Of + 1; #local Universal = Universal - 24; #end
  // days since 2000 Jan 0.0 UT
  #local Days = 367 * Year - int((7 * int((Year + int((Month + 9)) / 12))) / 4) + int((275 * Month) / 9)
                + Day_Of - 730530 + Universal / 24;
  // the sun's orbital elements: perihelion, eccentricity, mean anomaly, mean longitude
  #local Perihelion = 282.9404 + 4.70935E-5 * Days;
  #local Ecc = 0.016709 - 1.151E-9 * Days;
  #local Mean_Anomaly = 356.0470 + 0.9856002585 * Days;
  #local Mean_Anomaly = Mean_Anomaly - floor(Mean_Anomaly / 360) * 360;
  #local Mean_Longitude = Perihelion + Mean_Anomaly;
  #local Mean_Longitude = Mean_Longitude - floor(Mean_Longitude / 360) * 360;
  #local Obliquity = 23.4393 - 3.563E-7 * Days;
  // eccentric anomaly (one step of Kepler's equation), then true anomaly and longitude
  #local Eccentric = Mean_Anomaly + (180 / pi) * Ecc * sin(radians(Mean_Anomaly)) * (1 + Ecc * cos(radians(Mean_Anomaly)));
  #local Px = cos(radians(Eccentric)) - Ecc;
  #local Py = sin(radians(Eccentric)) * sqrt(1 - Ecc * Ecc);
  #local True_Anomaly = degrees(atan2(radians(Py), radians(Px)));
  #local Sun_Longitude = True_Anomaly + Perihelion;
  #local Sun_Longitude = Sun_Longitude - floor(Sun_Longitude / 360) * 360;
  // equatorial coordinates, then the hour angle from the local sidereal time
  #local Declination = degrees(asin(sin(radians(Obliquity)) * sin(radians(Sun_Longitude))));
  #local Right_Ascension = degrees(atan2(sin(radians(Sun_Longitude)) * cos(radians(Obliquity)), cos(radians(Sun_Longitude)))) / 15;
  #local Sidereal = Mean_Longitude / 15 + 12 + Universal + LONG / 15;
  #local Hour_Angle = (Sidereal - Right_Ascension) * 15;
  // horizontal coordinates
  #declare Al = degrees(asin(sin(radians(LAT)) * sin(radians(Declination))
                             + cos(radians(LAT)) * cos(radians(Declination)) * cos(radians(Hour_Angle))));
  #declare Az = degrees(atan2(sin(radians(Hour_Angle)),
                              cos(radians(Hour_Angle)) * sin(radians(LAT)) - tan(radians(Declination)) * cos(radians(LAT)))) + 180;
  #declare SolarPosition = vrotate(<0, 0, 1000000000>, <-Al, Az, 0>);
  (SolarPosition)
#end

#version SunPos_Inc_Temp;
#end
