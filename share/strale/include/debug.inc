// Strale's debug.inc: the same identifiers and values as POV-Ray 3.7's debug.inc.
// Small helpers for tracing a scene: messages switched by DEBUG, conditional messages,
// warnings and errors, and tracing of include files.
#ifndef (DEBUG_MCR)
#declare DEBUG_MCR = true;

// DEBUG switches Debug_Message on and off (Set_Debug(no) silences it).
#declare DEBUG = yes;

// Debug_Inc_Stack(): from now on each standard include file names itself when included.
#macro Debug_Inc_Stack() #declare View_POV_Include_Stack = 1; #end
#macro Set_Debug(Bool) #declare DEBUG = Bool; #end
#macro Debug_Message(Str) #if (DEBUG = yes) #debug Str #end #end

// Debug, Warning and Error: the message goes to that stream only when Condition holds
// (Error stops the parse).
#macro Debug(Condition, Message) #if (Condition) #debug Message #end #end
#macro Warning(Condition, Message) #if (Condition) #warning Message #end #end
#macro Error(Condition, Message) #if (Condition) #error Message #end #end
#end
