#declare A = 1;
Foo(1)
