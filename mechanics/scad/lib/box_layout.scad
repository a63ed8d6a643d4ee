// Where the boards sit in the electronics box; included by box.scad and box_lid.scad.
box_inner = [uno_pcb[0] + l298n_pcb[0] + 3 * box_gap, max(uno_pcb[1], l298n_pcb[1]) + 2 * box_gap, box_inner_h];
box_outer = box_inner + [2 * box_wall, 2 * box_wall, box_floor];
uno_origin = [box_wall + box_gap, box_wall + box_gap];
l298n_origin = [box_wall + 2 * box_gap + uno_pcb[0], box_wall + (box_inner[1] - l298n_pcb[1]) / 2];
l298n_hole_xy = [for (x = [-1, 1], y = [-1, 1])
  l298n_origin + l298n_pcb / 2 + l298n_hole_spacing / 2 * [x, y]];
lid_screw_xy = [for (x = [box_wall + 3, box_outer[0] - box_wall - 3], y = [box_wall + 3, box_outer[1] - box_wall - 3]) [x, y]];
vent_ys = [for (y = [box_wall + 8:box_vent_pitch:box_outer[1] - box_wall - 8 - box_vent_w]) y];
