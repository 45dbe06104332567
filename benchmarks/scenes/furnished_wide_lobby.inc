// Floor markings of furnished_wide_lobby.yaml (its include_sdl): thin flat boxes 1-3 mm above the
// floor. World ENU (x, y, z) is written as POV-Ray's <x, z, y> (src/fisheye_render/fisheye_render/sdl.py).
#declare T_mk_dark = texture { pigment { rgb <0.220, 0.200, 0.190> } finish { F_matte } }
// dark border band 0.3-0.45 m inside the left wall (y = +1.30..+1.45), round the turn
box { <0.3000, 0.0010, 1.3000>, <32.9500, 0.0030, 1.4500> texture { T_mk_dark } }
box { <32.8000, 0.0010, 1.4500>, <32.9500, 0.0030, 21.7000> texture { T_mk_dark } }
// dark border band 0.3-0.45 m inside the right wall (y = -1.45..-1.30)
box { <0.3000, 0.0010, -1.4500>, <35.7000, 0.0030, -1.3000> texture { T_mk_dark } }
box { <35.5500, 0.0010, -1.3000>, <35.7000, 0.0030, 21.7000> texture { T_mk_dark } }
// thin border line 0.6 m inside the left wall (y = +1.15)
box { <0.3000, 0.0010, 1.1300>, <33.1200, 0.0030, 1.1700> texture { T_mk_dark } }
box { <33.0800, 0.0010, 1.1700>, <33.1200, 0.0030, 21.7000> texture { T_mk_dark } }
// thin border line 0.6 m inside the right wall (y = -1.15)
box { <0.3000, 0.0010, -1.1700>, <35.4200, 0.0030, -1.1300> texture { T_mk_dark } }
box { <35.3800, 0.0010, -1.1300>, <35.4200, 0.0030, 21.7000> texture { T_mk_dark } }
