// Every dimension of the turntable, in millimetres, named once. The machine's own numbers (gear
// teeth, platter and object size, camera placement) come from the machine profile through the
// generated machine.scad (build/mechanics/generated/, on OPENSCADPATH): one source.
include <machine.scad>
assert(!is_undef(machine_gear_platter_teeth),
       "machine.scad is missing: build the mechanics-scad target and put build/mechanics/generated on OPENSCADPATH");

// --- printer and tolerances ---------------------------------------------------------------------
bed_size = 220;             // the smallest print bed every part must fit (square), e.g. Ender 3: 220 x 220
bed_height = 200;           // and its build height
clearance = 0.3;            // added to holes and sockets for a sliding fit
press_fit = 0.1;            // added to bearing seats
layer = 0.2;                // sacrificial bridge layer over holes printed from the bed

// --- fasteners (ISO metric, clearance diameters) --------------------------------------------------
m2_hole = 2.2;
m3_hole = 3.4;
m3_tap = 2.8;               // M3 screw cut straight into plastic
m3_head_d = 6.0;
m3_nut_af = 5.5;            // across flats
m3_nut_t = 2.4;
m5_hole = 5.5;
m5_nut_af = 8.0;
m5_nut_t = 4.0;
m8_hole = 8.4;
m8_head_af = 13.0;          // hex head of the M8 axle bolt, across flats
m8_head_t = 5.3;
tripod_screw_hole = 6.6;    // 1/4"-20 UNC camera screw, passes through

// --- bearings (608ZZ: 8 x 22 x 7) -----------------------------------------------------------------
bearing_id = 8;
bearing_od = 22;
bearing_w = 7;

// --- gear pair (teeth from the profile) ---------------------------------------------------------
gear_module = 1.5;          // mm of pitch diameter per tooth
gear_pressure_angle = 20;
gear_backlash = 0.2;        // mm along the pitch circle
gear_root_clearance = 0.25 * gear_module;
gear_face = 8;              // face width of both gears
gear_motor_teeth = machine_gear_motor_teeth;
gear_platter_teeth = machine_gear_platter_teeth;
gear_ratio = gear_platter_teeth / gear_motor_teeth;
pinion_pitch_r = gear_module * gear_motor_teeth / 2;
ring_pitch_r = gear_module * gear_platter_teeth / 2;
gear_centre_distance = pinion_pitch_r + ring_pitch_r;   // motor axis from the platter axis

// --- heights above the table (z = 0), all derived from the motor space ----------------------------
motor_space = 82;           // free height under the motor plate: a 37 mm DC gear motor with encoder
motor_plate_t = 5;
gear_z = 95;                // underside of the platter gear's teeth
gear_top_z = gear_z + gear_face;

// --- platter gear: a disc with the ring of teeth, riding on two 608 bearings ----------------------
platter_gear_web = 4;       // thickness of the disc inside the rim
platter_gear_rim = 8;       // radial width of the toothed rim
platter_hub_h = 18;         // two bearing seats and the cone between them
platter_hub_d = bearing_od + 8;
sector_screw_radii = [38, 58];  // screws holding each platter sector to the gear disc

// --- platter: printed as sectors that meet on the gear disc ---------------------------------------
platter_d = machine_platter_diameter;
platter_sectors = 4;        // a 260 mm platter does not fit a 220 mm bed; a quarter does
platter_t = 6;
platter_skirt_h = 8;        // stiffening rim at the edge, below the plate
platter_skirt_w = 3;
platter_rib_w = 3;          // radial rib in the middle of each sector, outside the pinion's path
platter_rib_h = 6;
platter_ring_step = 25;     // engraved centring rings for objects, every this many mm of radius
platter_ring_depth = 0.6;

// --- base: plate, axle tower, support rollers ----------------------------------------------------
base_d = 200;
base_plate_t = 5;
tower_d = 32;
tower_top_z = gear_top_z - platter_hub_h - 1;  // 1 mm for the washer under the hub
roller_count = 3;
roller_radius = 66;         // where the rollers touch the rim of the platter gear
roller_cheek_t = 4;
roller_cheek_gap = bearing_w + 1;
roller_post_w = 26;
base_rib_h = 10;            // ribs from the tower to the roller posts
base_rib_w = 4;
motor_angle = 0;            // direction of the motor from the axis, degrees
switch_angle = 120;         // direction of the home switch, between two rollers
boom_angle = 240;           // direction of the camera boom, between two rollers

// --- motor bracket: stands on the table, its plate under the pinion -------------------------------
bracket_plate_l = 64;
bracket_plate_w = 56;
bracket_leg_w = 8;
bracket_slot_travel = 3;    // radial adjustment of the gear mesh, each way
bracket_tab_l = 24;         // tab screwed to the base plate
bracket_window_l = 30;      // cable windows in both side walls (motor connector, encoder)
bracket_window_top = 10;    // wall left under the motor plate above the windows

// --- NEMA 17 stepper ----------------------------------------------------------------------------
nema17_body = 42.3;
nema17_length = 48;         // longest common body (34, 40 and 48 mm exist)
nema17_hole_spacing = 31;
nema17_boss_d = 22;
nema17_shaft_d = 5;
nema17_shaft_flat = 0.5;    // depth of the D flat
nema17_shaft_l = 24;

// --- DC gear motor with encoder (JGB37-520 class) -------------------------------------------------
dc_gearbox_d = 37;
dc_length = 78;             // gearbox + motor + encoder, without the shaft
dc_hole_circle = 31;        // face screws (M3) on this circle
dc_hole_count = 6;
dc_boss_d = 12.5;
dc_boss_offset = 7;         // shaft axis from the gearbox axis
dc_shaft_d = 6;
dc_shaft_flat = 0.5;
dc_shaft_l = 15;

// --- pinions -------------------------------------------------------------------------------------
stepper_pinion_hub_h = 7;
dc_pinion_hub_h = 4;
pinion_hub_d = 2 * (pinion_pitch_r - gear_module - gear_root_clearance) - 1;  // inside the roots: the ring's tips pass
pinion_bore_clearance = 0.15;
pinion_gap = 1;             // the pinion's clearance to the platter above and the motor plate below
pinion_top_z = gear_top_z - pinion_gap;   // its teeth engage gear_face - pinion_gap of the ring's
stepper_plate_top = pinion_top_z - gear_face - stepper_pinion_hub_h - pinion_gap;
dc_plate_top = pinion_top_z - gear_face - dc_pinion_hub_h - pinion_gap;

// --- home flag and switch (SS-5GL class roller-lever microswitch) ---------------------------------
flag_radius = 50;           // where the flag hangs under the platter gear web
flag_w = 10;
flag_t = 6;                 // radial
flag_drop = 10;             // below the web
switch_body = [19.8, 6.4, 10.2];  // length, thickness, height
switch_hole_spacing = 9.5;
switch_hole_d = m2_hole;
switch_post_w = 14;
switch_lever_h = 8;         // roller top above the body, lever free
switch_travel = 2;          // how far the flag presses the lever down

// --- electronics box: Arduino UNO and L298N module ----------------------------------------------
uno_pcb = [68.6, 53.3];
uno_holes = [[14.0, 2.5], [15.3, 50.7], [66.1, 7.6], [66.1, 35.5]];
uno_usb = [12.5, 11.0, 3.0];        // width, height, offset of its bottom above the PCB
uno_usb_y = 38.1;                   // centre of the USB-B socket along the board's short edge
uno_jack = [9.5, 11.0, 3.0];
uno_jack_y = 7.6;
l298n_pcb = [43, 43];
l298n_hole_spacing = 37;
l298n_height = 30;                  // with its heat sink
box_wall = 2.4;
box_floor = 2.4;
box_gap = 6;                        // between the boards and to the walls
box_inner_h = 40;
box_standoff_h = 6;
box_vent_w = 2.5;                   // ventilation slots beside and above the heat sink
box_vent_pitch = 5.5;
box_cable_slot = [14, 8];           // motor, sensor and 12 V cables leave here
lid_t = 2.4;
lid_lip = 3;
pot_hole = 7.5;                     // potentiometer bush in the lid
led_hole = 5.2;

// --- camera arm: a 20 x 20 aluminium profile boom and mast, printed joints ------------------------
// The boom lies in the base's socket (slide it to set the camera distance), the mast stands in the
// mast foot at the boom's end, the height clamp slides on the mast (height) and carries the tilt
// head on a horizontal M5 pivot (tilt). A camera or a phone tripod clamp takes the 1/4" screw.
profile_size = 20;                  // 2020 extrusion or square tube
camera_distance = machine_camera_distance;
camera_height = machine_camera_height;
socket_l = 40;                      // each joint grips the profile this long
joint_wall = 5;
clamp_boss_t = m5_nut_t + 2.5;      // outside a wall: the M5 clamp screw's nut pocket
tilt_head_arm = 30;                 // mast axis to the lens, towards the platter
boom_socket_r = base_d / 2 - socket_l; // inner end of the boom socket on the base
boom_length = camera_distance + tilt_head_arm - profile_size / 2 - joint_wall - boom_socket_r;
mast_length = gear_top_z + platter_t + camera_height + 150;
mast_foot_back = 40;                // foot plate behind the mast axis (away from the platter)
mast_foot_w = 90;                   // foot plate across the boom
mast_foot_t = 5;
tilt_ear_t = 6;
tilt_ear_l = 24;                    // from the sleeve's face to the ear's tip: the tongue swings clear
tilt_tongue_t = 8;                  // the head's tongue between the ears
tilt_pivot_r = 11;                  // the rounded end of the tongue around the pivot
tilt_plate = [50, 45, 6];           // camera plate: length (towards the platter), width, thickness
tilt_plate_z = 20;                  // its underside above the pivot axis: clears the ears to ±40° tilt
tilt_plate_x = 4;                   // its back edge from the pivot axis, towards the platter
tilt_screw_x = 30;                  // the 1/4" screw from the pivot, towards the platter

// --- quality: modest in tests (overridden with -D) ------------------------------------------------
$fa = 6;
$fs = 1;

assert(platter_d >= 250, "the platter must be at least 250 mm");
assert(machine_max_object_diameter <= platter_d, "the object must fit the platter");
assert(gear_centre_distance + pinion_pitch_r + gear_module < platter_d / 2 - platter_skirt_w,
       "the pinion must stay under the platter");
assert(dc_shaft_l - motor_plate_t - pinion_gap >= dc_pinion_hub_h + gear_face / 2,
       "the DC motor shaft must reach through the pinion's hub and half its teeth");
