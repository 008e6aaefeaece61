// String functions and str() formatting.
#macro S(Name, Text) #debug concat(Name, " = [", Text, "]\n") #end
S("str(pi, 0, 3)", str(pi, 0, 3))
S("str(pi, 10, 3)", str(pi, 10, 3))
S("str(pi, -10, 3)", str(pi, -10, 3))
S("str(pi, 0, 0)", str(pi, 0, 0))
S("str(pi, 0, -1)", str(pi, 0, -1))
S("str(-2.5, 0, 0)", str(-2.5, 0, 0))
S("str(2.5, 0, 0)", str(2.5, 0, 0))
S("str(1e10, 0, 2)", str(1e10, 0, 2))
S("str(1e-7, 0, -1)", str(1e-7, 0, -1))
S("str(123456789, 0, -1)", str(123456789, 0, -1))
S("str(0.1, 0, 20)", str(0.1, 0, 20))
S("str(-0.0001, 5, 2)", str(-0.0001, 5, 2))
S("str(42, 0, 1)", str(42, 0, 1))
S("str(42, 6, 0)", str(42, 6, 0))
S("str(-42, 6, 0)", str(-42, 6, 0))
S("str(1/3, 0, 16)", str(1/3, 0, 16))
S("str(2/3, 1, 5)", str(2/3, 1, 5))
S("concat", concat("a", "b", "cde", ""))
S("substr(\"Hello World\", 7, 5)", substr("Hello World", 7, 5))
S("substr(\"Hello\", 1, 1)", substr("Hello", 1, 1))
S("substr(\"Hello\", 2, 0)", substr("Hello", 2, 0))
S("strupr", strupr("Mixed Case 123"))
S("strlwr", strlwr("Mixed Case 123"))
S("chr(65)", chr(65))
S("chr(97)", chr(97))
S("chr(48)", chr(48))
S("escape tab", "a\tb")
S("escape quote", "say \"hi\"")
S("escape backslash", "c:\\dir")
S("file_exists(\"strings.pov\")", str(file_exists("strings.pov"), 0, 0))
S("file_exists(\"no_such.pov\")", str(file_exists("no_such.pov"), 0, 0))
S("strlen(\"\")", str(strlen(""), 0, 0))
S("strlen(concat)", str(strlen(concat("ab", "cde")), 0, 0))
S("val(\"  12abc\")", str(val("  12abc"), 0, 3))
S("val(\"0x10\")", str(val("0x10"), 0, 3))
S("asc(\"\")", str(asc(""), 0, 0))
#declare Str = "The quick brown fox";
#declare I = 1;
#declare Out = "";
#while (I <= strlen(Str))
  #if (substr(Str, I, 1) != " ")
    #declare Out = concat(Out, strupr(substr(Str, I, 1)));
  #end
  #declare I = I + 1;
#end
S("no spaces", Out)
#debug "plain line\n"
#debug "two "
#debug "pieces\n"
#debug concat("number in string: ", str(3, 0, 0), "\n")
