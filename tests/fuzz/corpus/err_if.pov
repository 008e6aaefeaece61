#if (1)
#declare X = 2;
