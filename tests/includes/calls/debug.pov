// Calls of every debug.inc macro (the #warning stream is not compared; Error only with a
// false condition, since a true one stops the parse).
Debug_Message("Debug_Message on\n")
Set_Debug(no)
Debug_Message("Debug_Message off: must not appear\n")
Probe_V("DEBUG after Set_Debug(no)", DEBUG)
Set_Debug(yes)
Debug_Message("Debug_Message on again\n")
Debug(1, "Debug true\n")
Debug(0, "Debug false: must not appear\n")
Warning(1, "Warning true")
Warning(0, "Warning false")
Error(0, "Error false")
Debug_Inc_Stack()
Probe_V("View_POV_Include_Stack", View_POV_Include_Stack)
#include "finish.inc"
