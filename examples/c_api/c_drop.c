#include <chutedyn/c_api.h>
#include <stdio.h>

int main(void) {
  static chutedyn_sim sim; /* caller-owned storage: no heap */
  const chutedyn_real alpha[] = {0.0, 1.5707963267948966}, cl[] = {0.0, -0.08}, cd[] = {0.8, 0.31},
                      cm[] = {0.0, 0.2}, wind[3] = {3.0, 0.0, 0.0}; /* Earth axes, m/s */
  const chutedyn_table table = {2, alpha, cl, cd, cm}; /* CL, CD, CM about the apex vs alpha */
  chutedyn_real y[CHUTEDYN_STATE_SIZE] = {0, 0, 30, 0, 0, 0, 0.5236}; /* w 30 m/s, theta 30 deg */
  const chutedyn_config config = {0.01, 0.0, CHUTEDYN_WIND_RAMP, {0, 0, 0}}; /* 100 Hz */
  chutedyn_params p;
  chutedyn_status s = chutedyn_params_defaults(&p);
  p.nominal_diameter_m = 7.32, p.inflated_diameter_m = 4.98, p.apex_to_centroid_m = 1.24;
  p.canopy_mass_kg = 8, p.canopy_inertia_equatorial_kg_m2 = 12, p.canopy_inertia_axial_kg_m2 = 20;
  p.payload_mass_kg = 100, p.payload_distance_m = 4.5, p.payload_drag_coefficient = 0.9;
  p.payload_reference_area_m2 = 0.25, p.payload_inertia_equatorial_kg_m2 = 8;
  p.payload_inertia_axial_kg_m2 = 2;
  if (s == CHUTEDYN_STATUS_OK) s = chutedyn_init(&sim, &p, &table, y, &config);
  for (int i = 0; i < 4000 && s == CHUTEDYN_STATUS_OK; ++i)
    s = chutedyn_step(&sim, wind, NULL);
  if (s == CHUTEDYN_STATUS_OK) s = chutedyn_get_state(&sim, y);
  printf("%s: x1 %.1f m, z1 %.1f m\n", chutedyn_status_name(s), y[CHUTEDYN_X1], y[CHUTEDYN_Z1]);
  const chutedyn_status ended = chutedyn_fini(&sim); /* the storage is free again */
  return s == CHUTEDYN_STATUS_OK && ended == CHUTEDYN_STATUS_OK ? 0 : 1;
}
