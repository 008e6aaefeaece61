#declare B = 2;
#declare A = Foo + B;
