// Floor markings of furnished_office_rug.yaml (its include_sdl): thin flat boxes 1-3 mm above the
// floor. World ENU (x, y, z) is written as POV-Ray's <x, z, y> (src/fisheye_render/fisheye_render/sdl.py).
#declare T_mk_rug = texture { pigment { rgb <0.480, 0.100, 0.100> } finish { F_matte } }
#declare T_mk_gold = texture { pigment { rgb <0.780, 0.620, 0.300> } finish { F_matte } }
// runner rug, corridor 0: 1.0 m wide (|y| <= 0.5 m from the centre line), a 1.5..26.0 m
box { <1.5000, 0.0010, -0.5000>, <26.0000, 0.0090, 0.5000> texture { T_mk_rug } }
box { <1.5500, 0.0090, 0.3800>, <25.9500, 0.0110, 0.4500> texture { T_mk_gold } }
box { <1.5500, 0.0090, -0.4500>, <25.9500, 0.0110, -0.3800> texture { T_mk_gold } }
box { <1.5500, 0.0090, -0.4500>, <1.6200, 0.0110, 0.4500> texture { T_mk_gold } }
box { <25.8800, 0.0090, -0.4500>, <25.9500, 0.0110, 0.4500> texture { T_mk_gold } }
// runner rug, corridor 1: 1.0 m wide (|y| <= 0.5 m from the centre line), a 2.5..18.0 m
box { <28.4000, 0.0010, 2.5000>, <29.4000, 0.0090, 18.0000> texture { T_mk_rug } }
box { <28.4500, 0.0090, 2.5500>, <28.5200, 0.0110, 17.9500> texture { T_mk_gold } }
box { <29.2800, 0.0090, 2.5500>, <29.3500, 0.0110, 17.9500> texture { T_mk_gold } }
box { <28.4500, 0.0090, 2.5500>, <29.3500, 0.0110, 2.6200> texture { T_mk_gold } }
box { <28.4500, 0.0090, 17.8800>, <29.3500, 0.0110, 17.9500> texture { T_mk_gold } }
