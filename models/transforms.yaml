# Named model transforms: each entry is a `model_changes:` list
# (docs/model_changes.md) that an experiment applies with
#   model_changes: [{transform: NAME, file: ../../models/transforms.yaml}]
# File names inside a transform are relative to this file.

# Virtual aging (docs/studies.md, study 3), applied to every muscle of the default
# model (runner2d.yaml):
# - Fo -30 %: PCSA -20 % and specific tension -12.5 % (0.8 x 0.875 = 0.7);
#   muscle mass = rho PCSA Lo falls with PCSA;
# - FT -30 % (relative), which also lowers a_R = a_rel_base + a_rel_ft FT and
#   changes tau_act and tau_deact (c0 + c1 FT%) and the FT-dependent energetics;
# - vmax 12 -> 9.6 Lo/s (set: the spec gives the older value);
# - SEC strain at Fo stays 4 % of Ls (sec_strain_at_fo is not changed, so
#   k_SE = Fo / (0.04 Ls)^2 falls with Fo: a more compliant SEC);
# - force-length unchanged (fl_width, optimal_length);
# - hip passive range 8 deg less in flexion and 13 deg less in extension (the
#   flexion- and extension-limiting exponential terms of the hip moment start
#   8 and 13 deg earlier).
aging:
  - {muscles: all, scale: {pcsa: 0.8, specific_tension: 0.875, ft: 0.7}}
  - {muscles: all, set: {vmax: 9.6}}
  - {passive_range: {joint: hip, flexion_deg: -8, extension_deg: -13}}
