#declare S = chr 65;
