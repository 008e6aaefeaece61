// Strale's screen.inc: the same identifiers and values as POV-Ray 3.7's screen.inc.
// A camera described by a few global settings, and macros that fix objects or textured
// planes to the screen in front of it. Including the file places that camera.
#ifndef (Screen_Inc_Temp)
#declare Screen_Inc_Temp = version;
#version 3.5;
#ifdef (View_POV_Include_Stack)
  #debug "including screen.inc\n"
#end

// Update_Camera(): (re)places the camera from Camera_Location, Camera_Look_At, Camera_Sky,
// Camera_Zoom (the direction length) and Camera_Aspect_Ratio, giving each unset one its
// default, and declares the camera frame CamL, CamD, CamR, CamU and Camera_Transform (which
// maps the camera's own space, +z forward, onto the scene).
#macro Update_Camera()
  #ifndef (Camera_Aspect_Ratio) #declare Camera_Aspect_Ratio = image_width / image_height; #end
  #ifndef (Camera_Location) #declare Camera_Location = <0, 0, 0>; #end
  #ifndef (Camera_Look_At) #declare Camera_Look_At = z; #end
  #ifndef (Camera_Sky) #declare Camera_Sky = y; #end
  #ifndef (Camera_Zoom) #declare Camera_Zoom = 1; #end
  #declare CamL = Camera_Location;
  #declare CamD = vnormalize(Camera_Look_At - CamL);
  #declare CamR = vnormalize(vcross(Camera_Sky, CamD));
  #declare CamU = vnormalize(vcross(CamD, CamR));
  #declare Camera_Transform = transform {
    matrix <CamR.x, CamR.y, CamR.z, CamU.x, CamU.y, CamU.z, CamD.x, CamD.y, CamD.z, CamL.x, CamL.y, CamL.z>
  }
  camera {
    direction CamD * Camera_Zoom
    right CamR * Camera_Aspect_Ratio
    up CamU
    sky Camera_Sky
    location CamL
  }
#end

Update_Camera()

// Setters: each changes one setting and replaces the camera.
#macro Set_Camera_Location(Loc) #declare Camera_Location = Loc; Update_Camera() #end
#macro Set_Camera_Look_At(LookAt) #declare Camera_Look_At = LookAt; Update_Camera() #end
#macro Set_Camera_Aspect_Ratio(Aspect) #declare Camera_Aspect_Ratio = Aspect; Update_Camera() #end
#macro Set_Camera_Aspect(Width, Height) #declare Camera_Aspect_Ratio = Width / Height; Update_Camera() #end
#macro Set_Camera_Sky(Sky) #declare Camera_Sky = Sky; Update_Camera() #end
#macro Set_Camera_Zoom(Zoom) #declare Camera_Zoom = Zoom; Update_Camera() #end
// Set_Camera_Angle(Angle): the zoom giving a horizontal field of view of Angle degrees.
#macro Set_Camera_Angle(Angle)
  #declare Camera_Zoom = 0.5 / tan(radians(Angle / 2)) * Camera_Aspect_Ratio;
  Update_Camera()
#end
#macro Set_Camera(Location, LookAt, Angle)
  #declare Camera_Location = Location;
  #declare Camera_Look_At = LookAt;
  Set_Camera_Angle(Angle)
  Update_Camera()
#end
// Reset_Camera(): back to the defaults.
#macro Reset_Camera()
  #undef Camera_Location
  #undef Camera_Aspect_Ratio
  #undef Camera_Look_At
  #undef Camera_Sky
  #undef Camera_Zoom
  Update_Camera()
#end

// Screen_Object(Object, Position, Spacing, Confine, Scaling): Object placed on the screen,
// Position <0,0> the lower left corner and <1,1> the upper right. With Confine on (<1,1,0>
// per axis) the object is kept inside the screen with a margin of Spacing. The object casts
// no shadow, is not reflected and not seen by radiosity.
#macro Screen_Object(Object, Position, Spacing, Confine, Scaling)
  #local High = max_extent(Object);
  #local Low = min_extent(Object);
  #local Centre = (High + Low) / 2;
  #local Half_Size = (High - Low) / 2;
  #local Place = (Position - 0.5) * 2;
  #local Offset = (<Place.x * Camera_Aspect_Ratio / 2, Place.y / 2, Camera_Zoom>
                   + (-Centre - Place * (Half_Size + Spacing)) * Confine);
  object {
    Object
    no_shadow
    no_reflection
    no_radiosity
    translate Offset
    scale Scaling
    transform { Camera_Transform }
  }
#end

// Screen_Plane(Texture, Scaling, LowerLeft, UpperRight): a textured rectangle covering the part
// of the screen between the two corners (each <0..1, 0..1>), the texture's unit square
// stretched over it.
#macro Screen_Plane(Texture, Scaling, BLCorner, TRCorner)
  box {
    <-0.000001, -0.000001, 0>, <1.000001, 1.000001, 0>
    texture { Texture }
    scale TRCorner * <1, 1, 0> - BLCorner * <1, 1, 0> + z
    translate BLCorner * <1, 1, 0> + <-0.5, -0.5, 0>
    scale <Camera_Aspect_Ratio, 1, 1>
    no_shadow
    no_reflection
    hollow on
    translate Camera_Zoom * z
    scale Scaling
    transform { Camera_Transform }
  }
#end

#version Screen_Inc_Temp;
#end
