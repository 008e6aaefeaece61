// Colours: rgb, rgbf, rgbt, rgbft, component access, colour arithmetic and promotion.
#macro C(Name, Col) #debug concat(Name, " = ", vstr(5, Col, ",", 0, 4), "\n") #end
#declare A = rgb <0.1, 0.2, 0.3>;
C("rgb <0.1,0.2,0.3>", A)
C("rgbf", rgbf <0.1, 0.2, 0.3, 0.4>)
C("rgbt", rgbt <0.1, 0.2, 0.3, 0.5>)
C("rgbft", rgbft <0.1, 0.2, 0.3, 0.4, 0.5>)
C("rgb 0.7", rgb 0.7)
C("color red 1", color red 1)
C("color red 1 green 0.5", color red 1 green 0.5)
C("colour blue 0.2 filter 0.3", colour blue 0.2 filter 0.3)
C("rgb x", rgb x)
C("A * 2", A * 2)
C("A + <0,0,0,0,1>", A + <0, 0, 0, 0, 1>)
C("color A filter 0.9", color A filter 0.9)
C("color A transmit 0.4", color A transmit 0.4)
C("rgb <1, 0.5, 0.25> red 0", rgb <1, 0.5, 0.25> red 0)
#declare F = rgbft <0.9, 0.8, 0.7, 0.6, 0.5>;
#debug concat("F.red F.green F.blue = ", str(F.red, 0, 2), " ", str(F.green, 0, 2), " ", str(F.blue, 0, 2), "\n")
#debug concat("F.filter F.transmit = ", str(F.filter, 0, 2), " ", str(F.transmit, 0, 2), "\n")
#debug concat("F.x F.y F.z F.t = ", str(F.x, 0, 2), " ", str(F.y, 0, 2), " ", str(F.z, 0, 2), " ", str(F.t, 0, 2), "\n")
#debug concat("F.gray = ", str(F.gray, 0, 4), "\n")
#debug concat("A.gray = ", str(A.gray, 0, 4), "\n")
#declare G = color rgb <1, 1, 1> * 0.5 + <0.1, 0.2, 0.3>;
C("G", G)
#declare H = <0.5, 0.5, 0.5, 0.1, 0.2>;
C("5-vector as colour", color H)
#declare R2 = rgb 2;
#debug concat("rgb 2 .filter = ", str(R2.filter, 0, 2), " .red = ", str(R2.red, 0, 2), "\n")
