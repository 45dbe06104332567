// Floor markings of furnished_hospital_ward.yaml (its include_sdl): thin flat boxes 1-3 mm above the
// floor. World ENU (x, y, z) is written as POV-Ray's <x, z, y> (src/fisheye_render/fisheye_render/sdl.py).
#declare T_mk_blue = texture { pigment { rgb <0.150, 0.350, 0.750> } finish { F_matte } }
#declare T_mk_green = texture { pigment { rgb <0.150, 0.600, 0.300> } finish { F_matte } }
#declare T_mk_yellow = texture { pigment { rgb <0.900, 0.720, 0.080> } finish { F_matte } }
// yellow guide line at y = +0.30 (0.3 m left of the centre line), round the turn
box { <0.4000, 0.0010, 0.2700>, <32.9800, 0.0030, 0.3300> texture { T_mk_yellow } }
box { <32.9200, 0.0010, -23.5000>, <32.9800, 0.0030, 0.2700> texture { T_mk_yellow } }
// green guide line at y = +0.45
box { <0.4000, 0.0010, 0.4200>, <33.1300, 0.0030, 0.4800> texture { T_mk_green } }
box { <33.0700, 0.0010, -23.5000>, <33.1300, 0.0030, 0.4200> texture { T_mk_green } }
// blue guide line at y = +0.60
box { <0.4000, 0.0010, 0.5700>, <33.2800, 0.0030, 0.6300> texture { T_mk_blue } }
box { <33.2200, 0.0010, -23.5000>, <33.2800, 0.0030, 0.5700> texture { T_mk_blue } }
