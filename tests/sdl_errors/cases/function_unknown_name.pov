#declare F = function(a) { a + b }
