#declare F = function { x + ) }
