// Calls of every arrays.inc macro; ARRAYS_WriteDF3 writes probe_out*.df3, compared as files.
#macro Probe_Array(Label, A)
  #local Txt = "";
  #for (I, 0, dimension_size(A, 1) - 1)
    #ifdef (A[I]) #local Txt = concat(Txt, " ", str(A[I], 0, 6)); #else #local Txt = concat(Txt, " -"); #end
  #end
  #debug concat(Label, ":", Txt, "\n")
#end
#declare Probe_R = seed(42);
#declare Probe_A = array[5] { 10, 20, 30, 40, 50 }
// POV-Ray's own Rand_Array_Item cannot end a float #declare (its #else branch follows the
// value), so it is probed on an array of objects
#declare Probe_Objs = array[4] { sphere { 0, 1 }, box { 0, 2 }, sphere { x, 0.5 }, box { -1, 0 } }
#for (I, 0, 9)
  #declare Probe_Item = object { Rand_Array_Item(Probe_Objs, Probe_R) }
  Probe_V(concat("Rand_Array_Item ", str(I, 0, 0)), max_extent(Probe_Item))
#end
Resize_Array(Probe_A, 8)
Probe_Array("Resize_Array 8", Probe_A)
Resize_Array(Probe_A, 3)
Probe_Array("Resize_Array 3", Probe_A)
#declare Probe_B = array[6] { 1, 2, 3, 4, 5, 6 }
Reverse_Array(Probe_B)
Probe_Array("Reverse_Array even", Probe_B)
#declare Probe_B = array[5] { 1, 2, 3, 4, 5 }
Reverse_Array(Probe_B)
Probe_Array("Reverse_Array odd", Probe_B)
#declare Probe_Stream = seed(7);
#declare Probe_Big = array[60]
#for (I, 0, 59) #declare Probe_Big[I] = int(rand(Probe_Stream) * 20); #end
Sort_Array(Probe_Big)
Probe_Array("Sort_Array", Probe_Big)
#declare Probe_Part = array[30]
#for (I, 0, 29) #declare Probe_Part[I] = rand(Probe_Stream); #end
Sort_Partial_Array(Probe_Part, 5, 24)
Probe_Array("Sort_Partial_Array", Probe_Part)
// a stable-sensitive sort: keys with ties, data carried along, custom macros
#declare Probe_Key = array[40]
#declare Probe_Data = array[40]
#for (I, 0, 39) #declare Probe_Key[I] = int(rand(Probe_Stream) * 5); #declare Probe_Data[I] = I; #end
#undef Sort_Compare
#undef Sort_Swap_Data
#macro Sort_Compare(Array, IdxA, IdxB) (Probe_Key[IdxA] > Probe_Key[IdxB]) #end
#macro Sort_Swap_Data(Array, IdxA, IdxB)
  #local K = Probe_Key[IdxA]; #declare Probe_Key[IdxA] = Probe_Key[IdxB]; #declare Probe_Key[IdxB] = K;
  #local D = Probe_Data[IdxA]; #declare Probe_Data[IdxA] = Probe_Data[IdxB]; #declare Probe_Data[IdxB] = D;
#end
Sort_Array(Probe_Data)
Probe_Array("Sort_Array custom keys", Probe_Key)
Probe_Array("Sort_Array custom data", Probe_Data)
// the two stages of the sort on their own
#declare Probe_Data = array[40]
#for (I, 0, 39) #declare Probe_Data[I] = I; #declare Probe_Key[I] = int(rand(Probe_Stream) * 9); #end
ARRAYS_HybridQuickSortStep(Probe_Data, 0, 39)
Probe_Array("ARRAYS_HybridQuickSortStep", Probe_Key)
ARRAYS_InsertionSort(Probe_Data, 0, 39)
Probe_Array("ARRAYS_InsertionSort", Probe_Key)
Probe_V("ARRAYS_QuickSortSeed next", rand(ARRAYS_QuickSortSeed))
#declare Probe_D1 = array[4] { 0, 0.5, 1, 0.25 }
ARRAYS_WriteDF3(Probe_D1, "probe_out1.df3", 8)
#declare Probe_D2 = array[3][2] { { 0.1, 0.2 }, { 0.3, 0.4 }, { 0.5, 0.6 } }
ARRAYS_WriteDF3(Probe_D2, "probe_out2.df3", 16)
// (POV-Ray's ARRAYS_WriteDF3 stops at unset elements, so every element is set)
#declare Probe_D3 = array[2][2][3]
#for (I, 0, 11) #declare Probe_D3[mod(I, 2)][mod(div(I, 2), 2)][div(I, 4)] = I / 11; #end
ARRAYS_WriteDF3(Probe_D3, "probe_out3.df3", 8)
