// Strale's rad_def.inc: the same identifiers and values as POV-Ray 3.7's rad_def.inc.
// Radiosity presets and the Rad_Settings macro.
#ifndef (Rad_Def2_Inc_Temp)
  #declare Rad_Def2_Inc_Temp = version;
  #version 3.5;
  #ifdef (View_POV_Include_Stack)
    #debug "including rad_def.inc\n"
  #end
  #declare Radiosity_Default = 0;
  #declare Radiosity_Debug = 1;
  #declare Radiosity_Fast = 2;
  #declare Radiosity_Normal = 3;
  #declare Radiosity_2Bounce = 4;
  #declare Radiosity_Final = 5;
  #declare Radiosity_OutdoorLQ = 6;
  #declare Radiosity_OutdoorHQ = 7;
  #declare Radiosity_OutdoorLight = 8;
  #declare Radiosity_IndoorLQ = 9;
  #declare Radiosity_IndoorHQ = 10;
  // Rad_Settings(Preset, Normal, Media) expands inside radiosity { }: the settings of one preset
  // (Radiosity_Debug .. Radiosity_IndoorHQ; Radiosity_Default leaves POV-Ray's defaults), then
  // whether normals and media are seen by radiosity rays (on/off).
  // Each preset row: pretrace_end, count, nearest_count, error_bound, recursion_limit,
  // low_error_factor, minimum_reuse. All presets share pretrace_start 0.08, gray_threshold 0,
  // brightness 1 and adc_bailout 0.005.
  #macro Rad_Settings(Nbr, Normal, Media)
    #local Preset_Name = array[11] { "Default", "Debug", "Fast", "Normal", "2Bounce", "Final",
      "OutdoorLQ", "OutdoorHQ", "OutdoorLight", "IndoorLQ", "IndoorHQ" }
    #local Preset = array[11][7] {
      { 0, 0, 0, 0, 0, 0, 0 },
      { 0.02, 10, 1, 0.3, 1, 0.8, 0.015 },
      { 0.02, 80, 5, 0.4, 1, 0.9, 0.025 },
      { 0.01, 200, 7, 0.3, 1, 0.75, 0.017 },
      { 0.01, 200, 7, 0.3, 2, 0.75, 0.017 },
      { 0.004, 800, 9, 0.2, 1, 0.7, 0.01 },
      { 0.01, 80, 4, 0.6, 1, 0.8, 0.015 },
      { 0.004, 500, 7, 0.1, 1, 0.5, 0.015 },
      { 0.01, 50, 4, 0.8, 1, 0.9, 0.015 },
      { 0.01, 80, 5, 0.7, 2, 0.8, 0.015 },
      { 0.004, 400, 8, 0.15, 3, 0.5, 0.015 }
    }
    #if (Nbr >= 1 & Nbr <= 10 & Nbr = int(Nbr))
      pretrace_start 0.08
      pretrace_end Preset[Nbr][0]
      count Preset[Nbr][1]
      nearest_count Preset[Nbr][2]
      error_bound Preset[Nbr][3]
      recursion_limit Preset[Nbr][4]
      low_error_factor Preset[Nbr][5]
      gray_threshold 0
      minimum_reuse Preset[Nbr][6]
      brightness 1
      adc_bailout 0.01 / 2
    #end
    #if (Nbr >= 0 & Nbr <= 10 & Nbr = int(Nbr))
      #debug concat("\nRadiosity_", Preset_Name[Nbr], " in use\n")
    #end
    normal Normal
    media Media
  #end
  #version Rad_Def2_Inc_Temp;
#end
