# Vision-only corridor flight in furnished buildings (benchmarks/scenes/furnished_*.yaml): shelving,
# lockers and cabinets hiding one wall's floor junction for 12-32 m, lane lines, guide stripes,
# rugs and tile borders parallel to the corridor, pale low-contrast walls, widths 1.6-3.5 m,
# five left and five right turns (mems navigation, the range sensor unused).
name: furnished_scenes
scenes: [../scenes/furnished_warehouse_aisle.yaml, ../scenes/furnished_school_lockers.yaml,
         ../scenes/furnished_hospital_ward.yaml, ../scenes/furnished_office_rug.yaml,
         ../scenes/furnished_narrow_service.yaml, ../scenes/furnished_wide_lobby.yaml,
         ../scenes/furnished_pale_gallery.yaml, ../scenes/furnished_library_stacks.yaml,
         ../scenes/furnished_factory_lanes.yaml, ../scenes/furnished_hotel_runner.yaml]
seeds: [0, 1]
resolution: 640x480
