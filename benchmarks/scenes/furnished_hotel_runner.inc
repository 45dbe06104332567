// Floor markings of furnished_hotel_runner.yaml (its include_sdl): thin flat boxes 1-3 mm above the
// floor. World ENU (x, y, z) is written as POV-Ray's <x, z, y> (src/fisheye_render/fisheye_render/sdl.py).
#declare T_mk_gold = texture { pigment { rgb <0.720, 0.560, 0.300> } finish { F_matte } }
#declare T_mk_runner = texture { pigment { rgb <0.260, 0.180, 0.340> } finish { F_matte } }
// gold carpet border band 0.2-0.3 m inside the left wall (y = +0.70..+0.80), round the turn
box { <0.2000, 0.0010, 0.7000>, <29.8000, 0.0030, 0.8000> texture { T_mk_gold } }
box { <29.7000, 0.0010, -17.8000>, <29.8000, 0.0030, 0.7000> texture { T_mk_gold } }
// gold carpet border band 0.2-0.3 m inside the right wall (y = -0.80..-0.70)
box { <0.2000, 0.0010, -0.8000>, <28.3000, 0.0030, -0.7000> texture { T_mk_gold } }
box { <28.2000, 0.0010, -17.8000>, <28.3000, 0.0030, -0.8000> texture { T_mk_gold } }
// central runner, corridor 0: |y| <= 0.3 m
box { <0.5000, 0.0010, -0.3000>, <27.5000, 0.0030, 0.3000> texture { T_mk_runner } }
box { <0.5000, 0.0030, 0.2550>, <27.5000, 0.0050, 0.2850> texture { T_mk_gold } }
box { <0.5000, 0.0030, -0.2850>, <27.5000, 0.0050, -0.2550> texture { T_mk_gold } }
// central runner, corridor 1: |y| <= 0.3 m
box { <28.7000, 0.0010, -17.5000>, <29.3000, 0.0030, -2.0000> texture { T_mk_runner } }
box { <29.2550, 0.0030, -17.5000>, <29.2850, 0.0050, -2.0000> texture { T_mk_gold } }
box { <28.7150, 0.0030, -17.5000>, <28.7450, 0.0050, -2.0000> texture { T_mk_gold } }
