// Strale's ior.inc: the same identifiers and values as POV-Ray 3.7's ior.inc.
// Refractive indices (ior*) and POV-Ray dispersion values (disp*) of glasses, gems and minerals.
#ifndef (Ior_Inc_Temp)
#declare Ior_Inc_Temp = version;
#version 3.7;
#ifdef (View_POV_Include_Stack)
  #debug "including ior.inc\n"
#end

// POV-Ray's dispersion value from a refractive index nD and a nominal dispersion (nG - nB):
// the ratio of the indices at the two ends of the spectrum.
#declare FnPovDispersion = function(ri, disp) { 1 + disp / (ri - disp / 2) }

// Optical glasses, from their indices at the F, D and C Fraunhofer lines.
#declare iorCrownGlassBaK1 = 1.57241;
#declare dispCrownGlassBaK1 = FnPovDispersion(1.57241, 1.58941 - 1.56949);
#declare iorCrownGlassBK7 = 1.51673;
#declare dispCrownGlassBK7 = FnPovDispersion(1.51673, 1.53024 - 1.51432);
#declare iorFlintGlassF2 = 1.61989;
#declare dispFlintGlassF2 = FnPovDispersion(1.61989, 1.65064 - 1.61503);
#declare iorFlintGlassLaSFN9 = 1.85002;
#declare dispFlintGlassLaSFN9 = FnPovDispersion(1.85002, 1.89844 - 1.84256);
#declare iorFlintGlassSF11 = 1.78446;
#declare dispFlintGlassSF11 = FnPovDispersion(1.78446, 1.84208 - 1.77599);

// Common names for the glasses above.
#declare iorCrownGlass = iorCrownGlassBK7;
#declare dispCrownGlass = dispCrownGlassBK7;
#declare iorFlintGlass = iorFlintGlassSF11;
#declare dispFlintGlass = dispFlintGlassSF11;
#declare iorWindowGlass = iorCrownGlassBK7;
#declare dispWindowGlass = dispCrownGlassBK7;
#declare iorGlass = iorWindowGlass;
#declare dispGlass = dispWindowGlass;

// Gems and minerals: index nD and nominal dispersion.
#declare iorAlmandineGarnet = 1.790;
#declare dispAlmandineGarnet = FnPovDispersion(1.790, 0.024);
#declare iorAndalusite = 1.64;
#declare dispAndalusite = FnPovDispersion(1.64, 0.016);
#declare iorAndraditeGarnet = 1.888;
#declare dispAndraditeGarnet = FnPovDispersion(1.888, 0.057);
#declare iorApatite = 1.63;
#declare dispApatite = FnPovDispersion(1.63, 0.013);
#declare iorBeryl = 1.58;
#declare dispBeryl = FnPovDispersion(1.58, 0.014);
#declare iorChromeDiopside = 1.69;
#declare dispChromeDiopside = FnPovDispersion(1.69, 0.019);
#declare iorChrysoberyl = 1.746;
#declare dispChrysoberyl = FnPovDispersion(1.746, 0.015);
#declare iorCubicZirconia = 2.16;
#declare dispCubicZirconia = FnPovDispersion(2.16, 0.060);
#declare iorCorundum = 1.766;
#declare dispCorundum = FnPovDispersion(1.766, 0.018);
#declare iorDemantoidGarnet = 1.885;
#declare dispDemantoidGarnet = FnPovDispersion(1.885, 0.057);
#declare iorDiamond = 2.417;
#declare dispDiamond = FnPovDispersion(2.417, 0.044);
#declare iorFluorite = 1.434;
#declare dispFluorite = FnPovDispersion(1.434, 0.007);
#declare iorGrossulariteGarnet = 1.740;
#declare dispGrossulariteGarnet = FnPovDispersion(1.740, 0.028);
#declare iorIolite = 1.55;
#declare dispIolite = FnPovDispersion(1.55, 0.017);
#declare iorKyanite = 1.73;
#declare dispKyanite = FnPovDispersion(1.73, 0.020);
#declare iorPeridot = 1.654;
#declare dispPeridot = FnPovDispersion(1.654, 0.020);
#declare iorPyropeGarnet = 1.74;
#declare dispPyropeGarnet = FnPovDispersion(1.74, 0.022);
#declare iorQuartz = 1.544;
#declare dispQuartz = FnPovDispersion(1.544, 0.013);
#declare iorRhodoliteGarnet = 1.76;
#declare dispRhodoliteGarnet = FnPovDispersion(1.76, 0.026);
#declare iorSpessartiteGarnet = 1.81;
#declare dispSpessartiteGarnet = FnPovDispersion(1.81, 0.027);
#declare iorSphene = 1.70;
#declare dispSphene = FnPovDispersion(1.70, 0.051);
#declare iorSpinel = 1.712;
#declare dispSpinel = FnPovDispersion(1.712, 0.020);
#declare iorTopaz = 1.620;
#declare dispTopaz = FnPovDispersion(1.620, 0.014);
#declare iorTourmaline = 1.624;
#declare dispTourmaline = FnPovDispersion(1.624, 0.017);
#declare iorTsavoriteGarnet = 1.740;
#declare dispTsavoriteGarnet = FnPovDispersion(1.740, 0.028);
#declare iorSpodumene = 1.67;
#declare dispSpodumene = FnPovDispersion(1.67, 0.017);
#declare iorZircon = 1.95;
#declare dispZircon = FnPovDispersion(1.95, 0.039);
#declare iorZoisite = 1.70;
#declare dispZoisite = FnPovDispersion(1.70, 0.030);

// Minerals with an index only (no dispersion listed).
#declare iorAdulariaMoonstone = 1.52;
#declare iorAmazonite = 1.53;
#declare iorAmber = 1.54;
#declare iorAndesine = 1.53;
#declare iorCoral = 1.486;
#declare iorIvory = 1.540;
#declare iorJadeite = 1.67;
#declare iorJasper = 1.54;
#declare iorLabradorite = 1.56;
#declare iorLapisLazuli = 1.5;
#declare iorMalachite = 1.655;
#declare iorMoissanite = 2.670;
#declare iorNephriteJade = 1.62;
#declare iorOpal = 1.45;
#declare iorOrthoclase = 1.52;
#declare iorPearl = 1.53;
#declare iorPrehnite = 1.64;
#declare iorTurquoise = 1.610;

// Stones known under another name share the values of their mineral.
#declare iorAgate = iorQuartz;
#declare dispAgate = dispQuartz;
#declare iorAlexandrite = iorChrysoberyl;
#declare dispAlexandrite = dispChrysoberyl;
#declare iorAmethyst = iorQuartz;
#declare dispAmethyst = dispQuartz;
#declare iorAmetrine = iorQuartz;
#declare dispAmetrine = dispQuartz;
#declare iorAquamarine = iorBeryl;
#declare dispAquamarine = dispBeryl;
#declare iorAventurine = iorQuartz;
#declare dispAventurine = dispQuartz;
#declare iorChalcedony = iorQuartz;
#declare dispChalcedony = dispQuartz;
#declare iorCitrine = iorQuartz;
#declare dispCitrine = dispQuartz;
#declare iorEmerald = iorBeryl;
#declare dispEmerald = dispBeryl;
#declare iorHiddenite = iorSpodumene;
#declare dispHiddenite = dispSpodumene;
#declare iorKunzite = iorSpodumene;
#declare dispKunzite = dispSpodumene;
#declare iorMorganite = iorBeryl;
#declare dispMorganite = dispBeryl;
#declare iorOnyx = iorQuartz;
#declare dispOnyx = dispQuartz;
#declare iorPadparadscha = iorCorundum;
#declare dispPadparadscha = dispCorundum;
#declare iorRoseQuartz = iorQuartz;
#declare dispRoseQuartz = dispQuartz;
#declare iorRuby = iorCorundum;
#declare dispRuby = dispCorundum;
#declare iorSapphire = iorCorundum;
#declare dispSapphire = dispCorundum;
#declare iorSmokyQuartz = iorQuartz;
#declare dispSmokyQuartz = dispQuartz;
#declare iorTanzanite = iorZoisite;
#declare dispTanzanite = dispZoisite;
#declare iorTigersEye = iorQuartz;
#declare dispTigersEye = dispQuartz;
#declare iorCyanite = iorKyanite;
#declare dispCyanite = dispKyanite;
#declare iorCZ = iorCubicZirconia;
#declare dispCZ = dispCubicZirconia;
#declare iorDisthene = iorKyanite;
#declare dispDisthene = dispKyanite;
#declare iorGarnetAlmandine = iorAlmandineGarnet;
#declare dispGarnetAlmandine = dispAlmandineGarnet;
#declare iorGarnetAndradite = iorAndraditeGarnet;
#declare dispGarnetAndradite = dispAndraditeGarnet;
#declare iorGarnetDemantoid = iorDemantoidGarnet;
#declare dispGarnetDemantoid = dispDemantoidGarnet;
#declare iorGarnetGrossularite = iorGrossulariteGarnet;
#declare dispGarnetGrossularite = dispGrossulariteGarnet;
#declare iorGarnetPyrope = iorPyropeGarnet;
#declare dispGarnetPyrope = dispPyropeGarnet;
#declare iorGarnetRhodolite = iorRhodoliteGarnet;
#declare dispGarnetRhodolite = dispRhodoliteGarnet;
#declare iorGarnetSpessartite = iorSpessartiteGarnet;
#declare dispGarnetSpessartite = dispSpessartiteGarnet;
#declare iorGarnetTsavorite = iorTsavoriteGarnet;
#declare dispGarnetTsavorite = dispTsavoriteGarnet;
#declare iorMunkrudite = iorKyanite;
#declare dispMunkrudite = dispKyanite;
#declare iorZirconia = iorCubicZirconia;
#declare dispZirconia = dispCubicZirconia;
#declare iorJadeNephrite = iorNephriteJade;
#declare iorFireOpal = iorOpal;
#declare iorMoonstoneAdularia = iorAdulariaMoonstone;
#declare iorMossOpal = iorOpal;

#version Ior_Inc_Temp;
#end
