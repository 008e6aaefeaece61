#declare A = rand(1);
