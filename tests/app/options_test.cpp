#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "app/strale/options.h"
#include "app/strale/progress.h"

using namespace strale::app;
namespace fs = std::filesystem;

static Options parse(std::vector<std::string> args) { return parse_command_line(args); }

TEST(Options, TheNotesCommandLine) {
  Options o = parse({"+IEx3.pov", "+X", "+D", "+W512", "+H512"});
  EXPECT_EQ(o.input, "Ex3.pov");
  EXPECT_EQ(o.width, 512);
  EXPECT_EQ(o.height, 512);
  EXPECT_TRUE(o.display);
  EXPECT_TRUE(o.allow_interrupt);
  EXPECT_EQ(output_path(o), "Ex3.png");
}

TEST(Options, BareSceneAndOutputBesideIt) {
  Options o = parse({"scenes/Ex3.pov"});
  EXPECT_EQ(o.input, "scenes/Ex3.pov");
  EXPECT_EQ(output_path(o), "scenes/Ex3.png");
  o = parse({"scenes/Ex3.pov", "+FP"});
  EXPECT_EQ(output_path(o), "scenes/Ex3.ppm");
  o = parse({"scenes/Ex3.pov", "+Oout"});
  EXPECT_EQ(output_path(o), "out.png");
  o = parse({"scenes/Ex3.pov", "+O-"});
  EXPECT_EQ(output_path(o), "-");
}

TEST(Options, CaseInsensitiveAndLastOneWins) {
  Options o = parse({"+w100", "+W200", "+a0.1", "-A", "+am1", "+r4", "+wt2", "-J"});
  EXPECT_EQ(o.width, 200);
  EXPECT_FALSE(o.antialias);
  EXPECT_DOUBLE_EQ(o.aa_threshold, 0.1);
  EXPECT_EQ(o.aa_method, 1);
  EXPECT_EQ(o.aa_depth, 4);
  EXPECT_EQ(o.threads, 2);
  EXPECT_FALSE(o.jitter);
  o = parse({"-A", "+A"});
  EXPECT_TRUE(o.antialias);
  EXPECT_DOUBLE_EQ(o.aa_threshold, 0.3);
}

TEST(Options, LibraryPathsAccumulate) {
  Options o = parse({"+La", "+L/b/c", "Library_Path=d"});
  ASSERT_EQ(o.library_paths.size(), 3u);
  EXPECT_EQ(o.library_paths[0], "a");
  EXPECT_EQ(o.library_paths[1], "/b/c");
  EXPECT_EQ(o.library_paths[2], "d");
}

TEST(Options, DebugStreamAndFormats) {
  Options o = parse({"+GDdebug.txt", "+FN16", "-GD"});
  ASSERT_TRUE(o.debug_file);
  EXPECT_EQ(*o.debug_file, "debug.txt");
  EXPECT_FALSE(o.debug_to_console);
  EXPECT_EQ(o.bits, 16);
  EXPECT_EQ(o.format, OutputFormat::Png);
  o = parse({"+FP"});
  EXPECT_EQ(o.format, OutputFormat::Ppm);
  o = parse({"-F"});
  EXPECT_FALSE(o.output_to_file);
}

TEST(Options, SubRegionNumbersAndFractions) {
  Options o = parse({"+W64", "+H64", "+SR0.5", "+SC0.25"});
  PixelRegion r = resolve_region(o);
  // As POV-Ray reports it: rows 33 to 64, columns 17 to 64 (1-based).
  EXPECT_EQ(r.first_row, 32);
  EXPECT_EQ(r.end_row, 64);
  EXPECT_EQ(r.first_col, 16);
  EXPECT_EQ(r.end_col, 64);
  o = parse({"+W64", "+H64", "+SR10", "+ER20", "+SC1", "+EC1"});
  r = resolve_region(o);
  EXPECT_EQ(r.first_row, 9);
  EXPECT_EQ(r.end_row, 20);
  EXPECT_EQ(r.first_col, 0);
  EXPECT_EQ(r.end_col, 1);
}

TEST(Options, UnknownAndMalformedOptionsAreErrors) {
  EXPECT_THROW(parse({"+Zfoo"}), OptionError);
  EXPECT_THROW(parse({"+Wabc"}), OptionError);
  EXPECT_THROW(parse({"+W0"}), OptionError);
  EXPECT_THROW(parse({"+I"}), OptionError);
  EXPECT_THROW(parse({"+FT"}), OptionError);
  EXPECT_THROW(parse({"--bogus"}), OptionError);
  EXPECT_THROW(parse({"Bogus_Key=1"}), OptionError);
  try {
    parse({"+W512", "+Q99"});
    FAIL();
  } catch (const OptionError& e) {
    EXPECT_NE(std::string(e.what()).find("command line argument 2"), std::string::npos);
  }
}

TEST(Options, IniFilesWithSectionsAndErrorLocations) {
  fs::path dir = fs::temp_directory_path() / "strale_ini_test";
  fs::create_directories(dir);
  fs::path ini = dir / "render.ini";
  std::ofstream(ini) << "; a comment\n"
                        "Width=320\n"
                        "Height = 240 ; trailing comment\n"
                        "Antialias=On\n"
                        "Antialias_Threshold=0.2\n"
                        "+L/opt/inc\n"
                        "[Big]\n"
                        "Width=1024\n"
                        "Input_File_Name=\"big scene.pov\"\n";
  Options o = parse({ini.string()});
  EXPECT_EQ(o.width, 1024);  // no section named: every section is read, in order
  EXPECT_EQ(o.height, 240);
  EXPECT_TRUE(o.antialias);
  EXPECT_DOUBLE_EQ(o.aa_threshold, 0.2);
  ASSERT_EQ(o.library_paths.size(), 1u);
  EXPECT_EQ(o.input, "big scene.pov");

  o = parse({ini.string() + "[big]", "+W10"});
  EXPECT_EQ(o.width, 10);  // later command-line switches win
  EXPECT_EQ(o.input, "big scene.pov");
  EXPECT_EQ(o.height, 600);  // the unnamed part is not read when a section is chosen

  fs::path bad = dir / "bad.ini";
  std::ofstream(bad) << "Width=320\n  Height=tall\n";
  try {
    parse({bad.string()});
    FAIL();
  } catch (const OptionError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(bad.string() + ":2:3: error:", 0), 0u) << e.what();
  }
  EXPECT_THROW(parse({(dir / "missing.ini").string()}), OptionError);
  fs::remove_all(dir);
}

TEST(Options, UnrestrictedFilesSwitch) {
  EXPECT_FALSE(parse({"scene.pov"}).unrestricted_files);
  EXPECT_TRUE(parse({"scene.pov", "--unrestricted-files"}).unrestricted_files);
  EXPECT_THROW(parse({"scene.pov", "--unrestricted-file"}), OptionError);
}

// Issue 12: +O names keep the format's extension, as POV-Ray 3.7 adds it, so the image never
// replaces the scene or an INI file.
TEST(Options, OutputNamesGetTheFormatsExtension) {
  EXPECT_EQ(output_path(parse({"Ex3.pov", "+OEx3.pov"})), "Ex3.pov.png");
  EXPECT_EQ(output_path(parse({"Ex3.pov", "+Orender.ini"})), "render.ini.png");
  EXPECT_EQ(output_path(parse({"Ex3.pov", "+Oa.png", "+FP"})), "a.png.ppm");
  EXPECT_EQ(output_path(parse({"Ex3.pov", "+Oa.png"})), "a.png");
  EXPECT_EQ(output_path(parse({"Ex3.pov", "+OA.PNG"})), "A.PNG");
}

TEST(Options, OutOfRangeAntialiasAndJitterAreRefused) {
  for (const char* bad : {"+A5", "+A-1", "+J-5", "+J2"})
    EXPECT_THROW(parse({"s.pov", bad}), OptionError) << bad;
  EXPECT_DOUBLE_EQ(parse({"s.pov", "+A3"}).aa_threshold, 3.0);
  EXPECT_DOUBLE_EQ(parse({"s.pov", "+J0.5"}).jitter_amount, 0.5);
  EXPECT_THROW(parse({"s.pov", "Antialias_Threshold=-0.1"}), OptionError);
}

TEST(Options, ASwitchValueAfterASpaceIsNotTheScene) {
  try {
    parse({"s.pov", "+A", "0.3"});
    FAIL();
  } catch (const OptionError& e) {
    EXPECT_NE(std::string(e.what()).find("'0.3' is not a scene file"), std::string::npos)
        << e.what();
  }
}

TEST(Options, AMissingIniSectionWarnsAndCrOnlyLinesCount) {
  fs::path dir = fs::temp_directory_path() / "strale_ini_section_test";
  fs::create_directories(dir);
  fs::path ini = dir / "r.ini";
  std::ofstream(ini, std::ios::binary) << "[A]\rWidth=16\r[B]\rHeight=tall\r";
  Options o = parse({ini.string() + "[C]"});
  ASSERT_EQ(o.warnings.size(), 1u);
  EXPECT_EQ(o.warnings[0], ini.string() + ": warning: no section [C] in this INI file, so "
                                          "nothing was read from it");
  EXPECT_EQ(o.width, 800);
  EXPECT_EQ(parse({ini.string() + "[A]"}).width, 16);
  try {
    parse({ini.string() + "[B]"});
    FAIL();
  } catch (const OptionError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(ini.string() + ":4:1: error:", 0), 0u) << e.what();
  }
  EXPECT_EQ(o.ini_files, std::vector<std::string>{ini.string()});
  fs::remove_all(dir);
}

// Anti-aliasing renders the rows twice: the line says which pass, never "6000 of 6000 rows" for
// a 3000-row image.
TEST(Progress, NamesThePassNotADoubledRowCount) {
  char buf[512] = {};
  std::FILE* f = fmemopen(buf, sizeof buf - 1, "w");
  ASSERT_NE(f, nullptr);
  {
    Progress p(f, 3000);
    p.update(6000, 6000);
    p.finish();
  }
  std::fclose(f);
  std::string text(buf);
  EXPECT_NE(text.find("Rendering: 3000 of 3000 rows, pass 2 of 2 (100%)"), std::string::npos)
      << text;
}

// Found by options_fuzz (+SR0555...5, 42 digits): a row number past int's
// range was converted to int before it was clamped to the image.
TEST(Options, HugeRowAndColumnNumbersClampToTheImage) {
  PixelRegion r = resolve_region(parse({"s.pov", "+W20", "+H10", "+SR1e40", "+EC555555555555"}));
  EXPECT_EQ(r.first_row, 10);
  EXPECT_EQ(r.end_col, 20);
  r = resolve_region(parse({"s.pov", "+W20", "+H10", "+ER99999999999", "+SC2"}));
  EXPECT_EQ(r.end_row, 10);
  EXPECT_EQ(r.first_col, 1);
}

TEST(Options, AClockGivenTurnsClockOn) {
  // Measured: povray's clock_on is 1 with +K0 and 0 without a clock.
  Options o = parse({"scene.pov"});
  EXPECT_FALSE(o.clock_on);
  o = parse({"scene.pov", "+K0"});
  EXPECT_TRUE(o.clock_on);
  EXPECT_EQ(o.clock, 0);
  o = parse({"scene.pov", "+K0.5"});
  EXPECT_TRUE(o.clock_on);
  EXPECT_EQ(o.clock, 0.5);
}
