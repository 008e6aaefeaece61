// Built-in vector functions, printed with vstr at 6 decimals.
#macro V(Name, A) #debug concat(Name, " = <", vstr(3, A, ", ", 0, 6), ">\n") #end
V("vnormalize(<3, 4, 0>)", vnormalize(<3, 4, 0>))
V("vnormalize(<1, 1, 1>)", vnormalize(<1, 1, 1>))
V("vcross(x, y)", vcross(x, y))
V("vcross(<1, 2, 3>, <4, 5, 6>)", vcross(<1, 2, 3>, <4, 5, 6>))
V("vrotate(x, <0, 0, 90>)", vrotate(x, <0, 0, 90>))
V("vrotate(<1, 2, 3>, <30, 45, 60>)", vrotate(<1, 2, 3>, <30, 45, 60>))
V("vrotate(<1, 0, 0>, y*90)", vrotate(<1, 0, 0>, y*90))
V("vaxis_rotate(x, y, 90)", vaxis_rotate(x, y, 90))
V("vaxis_rotate(<1, 2, 3>, <1, 1, 0>, 33)", vaxis_rotate(<1, 2, 3>, <1, 1, 0>, 33))
V("vaxis_rotate(z, <0.3, -0.2, 0.9>, -120)", vaxis_rotate(z, <0.3, -0.2, 0.9>, -120))
#declare Sph = sphere { <1, 2, 3>, 0.5 }
#declare Bx = box { -1, 1 scale <2, 3, 4> translate x }
V("min_extent(sphere)", min_extent(Sph))
V("max_extent(sphere)", max_extent(Sph))
V("min_extent(box scaled)", min_extent(Bx))
V("max_extent(box scaled)", max_extent(Bx))
V("vlength promoted 2", 2 * vnormalize(<0, 0, 5>))
V("<1, 2, 3> * <2, 3, 4>", <1, 2, 3> * <2, 3, 4>)
V("<1, 2, 3> / <2, 4, 8>", <1, 2, 3> / <2, 4, 8>)
V("<1, 2, 3> + 1", <1, 2, 3> + 1)
V("1 - <1, 2, 3>", 1 - <1, 2, 3>)
V("-<1, -2, 3>", -<1, -2, 3>)
V("x + y + z", x + y + z)
V("<1, 2> promoted", <1, 2>)
V("5 promoted", 5)
V("abs(<-1, 2, -3>)", <abs(-1), abs(2), abs(-3)>)
#declare A = <1, 2, 3>;
#declare A = A * 2 + <0.5, 0.25, 0.125>;
V("A", A)
#debug concat("A.x A.y A.z = ", str(A.x, 0, 3), " ", str(A.y, 0, 3), " ", str(A.z, 0, 3), "\n")
#debug concat("A.u A.v = ", str(A.u, 0, 3), " ", str(A.v, 0, 3), "\n")
#declare B4 = <1, 2, 3, 4>;
#declare B5 = <1, 2, 3, 4, 5>;
#debug concat("B4 = ", vstr(4, B4, ",", 0, 2), "\n")
#debug concat("B5 = ", vstr(5, B5, ",", 0, 2), "\n")
#debug concat("B5 * 2 = ", vstr(5, B5 * 2, ",", 0, 2), "\n")
#debug concat("B4.t = ", str(B4.t, 0, 2), "\n")
#declare V2 = <3, 4>;
#debug concat("V2 = ", vstr(2, V2, "/", 0, 1), " len ", str(vlength(V2), 0, 3), "\n")
#debug concat("vstr 3 of 2-D = ", vstr(3, V2, ",", 0, 1), "\n")
#debug concat("vstr 5 of 3-D = ", vstr(5, <1, 2, 3>, ",", 0, 1), "\n")
#debug concat("vstr width = [", vstr(3, <1.5, -2, 300>, "|", 8, 2), "]\n")
#debug concat("vstr -1 = ", vstr(3, <1.5, 0.125, 1/3>, ",", 0, -1), "\n")
#debug concat("vdot(x+y, y+z) = ", str(vdot(x+y, y+z), 0, 3), "\n")
