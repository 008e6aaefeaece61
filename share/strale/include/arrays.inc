// Strale's arrays.inc: the same identifiers and values as POV-Ray 3.7's arrays.inc.
// Macros for arrays: random pick, resize, reverse, sort (with replaceable compare and swap
// macros) and writing density files (df3).
#ifndef (ARRAYS_INC_TEMP)
#declare ARRAYS_INC_TEMP = version;
#version 3.5;
#ifdef (View_POV_Include_Stack)
  #debug "including arrays.inc\n"
#end

// Rand_Array_Item(Array, Stream): one element of a 1-D array, chosen with rand(Stream).
#macro Rand_Array_Item(Array, Stream)
  #if (dimensions(Array) != 1)
    #error "The Rand_Array_Item() macro only works for 1D arrays."
  #end
  Array[floor(rand(Stream) * 0.9999999 * dimension_size(Array, 1))]
#end

// Resize_Array(Array, Size): replaces a 1-D array by one of the new size keeping the elements
// that fit (elements never set stay unset).
#macro Resize_Array(Array, NewSize)
  #if (dimensions(Array) != 1)
    #error "The Resize_Array() macro only works for 1D arrays."
  #end
  #local Resized = array[NewSize]
  #local Kept = min(NewSize, dimension_size(Array, 1));
  #for (Index, 0, Kept - 1)
    #ifdef (Array[Index]) #local Resized[Index] = Array[Index]; #end
  #end
  #declare Array = Resized
#end

// Reverse_Array(Array): reverses a 1-D array in place.
#macro Reverse_Array(Array)
  #if (dimensions(Array) != 1)
    #error "The Reverse_Array() macro only works for 1D arrays."
  #end
  #local Last = dimension_size(Array, 1) - 1;
  #local Front = 0;
  #while (Front < Last / 2)
    #local Kept = Array[Front];
    #local Array[Front] = Array[Last - Front];
    #local Array[Last - Front] = Kept;
    #local Front = Front + 1;
  #end
#end

// Sorting. Sort_Compare(Array, A, B) says whether element A goes before element B and
// Sort_Swap_Data(Array, A, B) exchanges them; a scene may redefine both (for instance to sort
// parallel arrays or by a key) after including this file.
#macro Sort_Compare(Array, IdxA, IdxB) (Array[IdxA] < Array[IdxB]) #end
#macro Sort_Swap_Data(Array, IdxA, IdxB)
  #local Kept = Array[IdxA];
  #declare Array[IdxA] = Array[IdxB];
  #declare Array[IdxB] = Kept;
#end

// Sort_Array(Array) sorts a whole 1-D array; Sort_Partial_Array(Array, First, Last) sorts the
// elements First..Last. Quicksort with random pivots cuts the range into runs of about ten,
// which an insertion sort then finishes.
#macro Sort_Array(Array)
  Sort_Partial_Array(Array, 0, dimension_size(Array, 1) - 1)
#end
#macro Sort_Partial_Array(Array, FirstInd, LastInd)
  ARRAYS_HybridQuickSortStep(Array, FirstInd, LastInd)
  ARRAYS_InsertionSort(Array, FirstInd, LastInd)
#end

// The random stream of the pivots (so that sorting is repeatable from run to run).
#declare ARRAYS_QuickSortSeed = seed(0);

#macro ARRAYS_HybridQuickSortStep(Array, FirstInd, LastInd)
  #local Low = FirstInd;
  #while (Low < LastInd - 10)
    // move a random pivot to the front, then partition around it (Hoare's scheme)
    Sort_Swap_Data(Array, Low, Low + rand(ARRAYS_QuickSortSeed) * (LastInd - Low))
    #local Left = Low - 1;
    #local Right = LastInd + 1;
    #local Split = -1;
    #while (Split < 0)
      #local Right = Right - 1;
      #while (Sort_Compare(Array, Low, Right)) #local Right = Right - 1; #end
      #local Left = Left + 1;
      #while (Sort_Compare(Array, Left, Low)) #local Left = Left + 1; #end
      #if (Left < Right)
        Sort_Swap_Data(Array, Left, Right)
      #else
        #local Split = Right;
      #end
    #end
    // recurse into the lower part, loop on the upper one
    ARRAYS_HybridQuickSortStep(Array, Low, Split)
    #local Low = Split + 1;
  #end
#end

#macro ARRAYS_InsertionSort(Array, FirstInd, LastInd)
  #for (Next, FirstInd + 1, LastInd)
    // sink element Next towards the front while it goes before its neighbour
    #local At = Next;
    #while (At > FirstInd)
      #if (Sort_Compare(Array, At, At - 1))
        Sort_Swap_Data(Array, At, At - 1)
        #local At = At - 1;
      #else
        #local At = 0;
      #end
    #end
  #end
#end

// ARRAYS_WriteDF3(Array, File, Bits): writes a 1-, 2- or 3-D array of values in [0, 1] as a
// density file of 8 or 16 bits per voxel (unset elements as 0), x varying fastest.
#macro ARRAYS_WriteDF3(Array, FileName, BitDepth)
  #if (BitDepth != 8 & BitDepth != 16)
    #error "ARRAYS_WriteDF3: bit depth not supported\n"
  #end
  #local Dims = dimensions(Array);
  #if (Dims < 1 | Dims > 3)
    #error "ARRAYS_WriteDF3: number of dimensions not supported\n"
  #end
  #local Size = <dimension_size(Array, 1), 1, 1>;
  #if (Dims > 1) #local Size = <Size.x, dimension_size(Array, 2), 1>; #end
  #if (Dims > 2) #local Size = <Size.x, Size.y, dimension_size(Array, 3)>; #end
  #if ((Size.x > 65535) | (Size.y > 65535) | (Size.z > 65535))
    #error "ARRAYS_WriteDF3: dimension size not supported\n"
  #end
  #fopen ARRAYS_Temp_File FileName write
  #write (ARRAYS_Temp_File, uint16be <Size.x, Size.y, Size.z>)
  #for (IndZ, 0, Size.z - 1)
    #for (IndY, 0, Size.y - 1)
      #for (IndX, 0, Size.x - 1)
        #switch (Dims)
          #case (1) #local Is_Set = defined(Array[IndX]); #break
          #case (2) #local Is_Set = defined(Array[IndX][IndY]); #break
          #case (3) #local Is_Set = defined(Array[IndX][IndY][IndZ]); #break
        #end
        #local Value = 0;
        #if (Is_Set)
          #switch (Dims)
            #case (1) #local Value = Array[IndX]; #break
            #case (2) #local Value = Array[IndX][IndY]; #break
            #case (3) #local Value = Array[IndX][IndY][IndZ]; #break
          #end
        #end
        #if (BitDepth = 8)
          #write (ARRAYS_Temp_File, uint8 Value * 255)
        #else
          #write (ARRAYS_Temp_File, uint16be Value * 65535)
        #end
      #end
    #end
  #end
  #fclose ARRAYS_Temp_File
#end

#version ARRAYS_INC_TEMP;
#end
