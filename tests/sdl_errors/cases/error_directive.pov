#declare A = 1;
#error "boom here"
