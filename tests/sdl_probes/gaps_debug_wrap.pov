// POV-Ray breaks long #debug text into lines of at most 79 characters at a space.
#debug concat("v7: [-98765] [-98765.432] [-98765.43] [-98765.4321] [-98765.432100] [-98765.432100000]", "\n")
#debug "a b c d e f g h i j k l m n o p q r s t u v w x y z a b c d e f g h i j k l m n o p q r s t u v w x y z\n"
#debug "nospacesnospacesnospacesnospacesnospacesnospacesnospacesnospacesnospacesnospacesnospaces\n"
