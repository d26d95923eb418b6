format: lumbarfdk.muscle_parameters/1
generated_by: scripts/derive_muscle_parameters.py
generated_on: '2026-12-16'
frame_and_units: lengths in m at the source size (MyoTorso, load_model(scaled=False)); scaled with the
  subject's length scale like every muscle length
rule: 'L0 = l_max - l_min; LT = (l_max + l_min)/2 - L0 (one-axis sweeps of the URDF range of motion: flexion-extension,
  lateral bend, axial twist, every level at the same fraction of its limit); the excursion maps onto normalised
  length 0.5..1.5, its middle onto 1.0'
why: In the packaged myo-sim 0.2.4 release each muscle's whole excursion is normalised onto its MuJoCo
  'range'; for these muscles the range spans 0.02-0.32 of normalised length, which gives optimal fibre
  lengths (0.26-1.85 m) longer than the whole muscle-tendon unit (2-36 cm) and negative tendon slack lengths,
  i.e. a flat force-length curve. Published per-muscle values (Christophy et al. 2012, Lumbar_C_238.osim)
  were not available to us in numbers; the rule uses only the model's own geometry.
sources:
- Christophy M, Faruk Senan NA, Lotz JC, O'Reilly OM (2012) A musculoskeletal model for the lumbar spine.
  Biomech Model Mechanobiol 11:19-34 (the model MyoTorso derives from)
- MyoHub/myo_sim, models/torso/README.md, changelog 2026-08-02 (the list of 16 severely inflated muscles;
  upstream restored them from Lumbar_C_238.osim after release 0.2.4)
- Ward SR, Kim CW, Eng CM, et al. (2009) Architectural analysis and intraoperative measurements demonstrate
  the unique design of the multifidus muscle for lumbar spine stability. J Bone Joint Surg Am 91:176-185
  (multifidus normalised fibre length 5.66 +- 0.65 cm, mean +- SE; plausibility check only)
- Bogduk N, Pearcy M, Hadfield G (1992) Anatomy and biomechanics of psoas major. Clin Biomech 7:109-119
  (psoas fibre length 3-8 cm in the anterior fascicles, 3-5 cm in the posterior ones; plausibility check
  only)
muscles:
  Ps_L1_VB:
    source_optimal_fibre_length_m: 1.152309
    source_tendon_slack_length_m: -0.953828
    mt_length_neutral_m: 0.25559
    mt_length_min_m: 0.223539
    mt_length_max_m: 0.271819
    optimal_fibre_length_m: 0.04828
    tendon_slack_length_m: 0.199399
    normalised_length_neutral: 1.1638
  Ps_L1_L2_IVD:
    source_optimal_fibre_length_m: 1.403466
    source_tendon_slack_length_m: -1.180784
    mt_length_neutral_m: 0.234345
    mt_length_min_m: 0.209067
    mt_length_max_m: 0.250538
    optimal_fibre_length_m: 0.041471
    tendon_slack_length_m: 0.188332
    normalised_length_neutral: 1.1095
  IL_R5:
    source_optimal_fibre_length_m: 1.002089
    source_tendon_slack_length_m: -0.673728
    mt_length_neutral_m: 0.356565
    mt_length_min_m: 0.330261
    mt_length_max_m: 0.417176
    optimal_fibre_length_m: 0.086915
    tendon_slack_length_m: 0.286804
    normalised_length_neutral: 0.8026
  LTpT_T5:
    source_optimal_fibre_length_m: 0.649898
    source_tendon_slack_length_m: -0.315503
    mt_length_neutral_m: 0.3237
    mt_length_min_m: 0.310155
    mt_length_max_m: 0.357603
    optimal_fibre_length_m: 0.047447
    tendon_slack_length_m: 0.286432
    normalised_length_neutral: 0.7855
  LTpL_L4:
    source_optimal_fibre_length_m: 0.407303
    source_tendon_slack_length_m: -0.312071
    mt_length_neutral_m: 0.074003
    mt_length_min_m: 0.068116
    mt_length_max_m: 0.086265
    optimal_fibre_length_m: 0.018149
    tendon_slack_length_m: 0.059042
    normalised_length_neutral: 0.8243
  QL_post_I.3-L3:
    source_optimal_fibre_length_m: 0.187205
    source_tendon_slack_length_m: -0.097755
    mt_length_neutral_m: 0.060649
    mt_length_min_m: 0.04349
    mt_length_max_m: 0.079172
    optimal_fibre_length_m: 0.035682
    tendon_slack_length_m: 0.025648
    normalised_length_neutral: 0.9809
  QL_mid_L3-12.2:
    source_optimal_fibre_length_m: 1.505778
    source_tendon_slack_length_m: -1.439138
    mt_length_neutral_m: 0.078927
    mt_length_min_m: 0.071212
    mt_length_max_m: 0.092582
    optimal_fibre_length_m: 0.02137
    tendon_slack_length_m: 0.060527
    normalised_length_neutral: 0.861
  QL_ant_I.2-T12:
    source_optimal_fibre_length_m: 0.588722
    source_tendon_slack_length_m: -0.382933
    mt_length_neutral_m: 0.142424
    mt_length_min_m: 0.114627
    mt_length_max_m: 0.166853
    optimal_fibre_length_m: 0.052227
    tendon_slack_length_m: 0.088513
    normalised_length_neutral: 1.0323
  MF_m2t.1:
    source_optimal_fibre_length_m: 1.847835
    source_tendon_slack_length_m: -1.756962
    mt_length_neutral_m: 0.071213
    mt_length_min_m: 0.059051
    mt_length_max_m: 0.103321
    optimal_fibre_length_m: 0.04427
    tendon_slack_length_m: 0.036916
    normalised_length_neutral: 0.7747
  MF_m3t.1:
    source_optimal_fibre_length_m: 0.517827
    source_tendon_slack_length_m: -0.350964
    mt_length_neutral_m: 0.117749
    mt_length_min_m: 0.10656
    mt_length_max_m: 0.145286
    optimal_fibre_length_m: 0.038726
    tendon_slack_length_m: 0.087197
    normalised_length_neutral: 0.7889
  MF_m3t.2:
    source_optimal_fibre_length_m: 0.563689
    source_tendon_slack_length_m: -0.443933
    mt_length_neutral_m: 0.097627
    mt_length_min_m: 0.086662
    mt_length_max_m: 0.124489
    optimal_fibre_length_m: 0.037827
    tendon_slack_length_m: 0.067748
    normalised_length_neutral: 0.7899
  MF_m3t.3:
    source_optimal_fibre_length_m: 0.939507
    source_tendon_slack_length_m: -0.816327
    mt_length_neutral_m: 0.097627
    mt_length_min_m: 0.086662
    mt_length_max_m: 0.124489
    optimal_fibre_length_m: 0.037827
    tendon_slack_length_m: 0.067748
    normalised_length_neutral: 0.7899
  MF_m4s:
    source_optimal_fibre_length_m: 1.100341
    source_tendon_slack_length_m: -1.013637
    mt_length_neutral_m: 0.053739
    mt_length_min_m: 0.048252
    mt_length_max_m: 0.066397
    optimal_fibre_length_m: 0.018145
    tendon_slack_length_m: 0.039179
    normalised_length_neutral: 0.8024
  MF_m5s:
    source_optimal_fibre_length_m: 0.367048
    source_tendon_slack_length_m: -0.331213
    mt_length_neutral_m: 0.021267
    mt_length_min_m: 0.018735
    mt_length_max_m: 0.026855
    optimal_fibre_length_m: 0.00812
    tendon_slack_length_m: 0.014675
    normalised_length_neutral: 0.8119
  MF_m4.laminar:
    source_optimal_fibre_length_m: 0.384152
    source_tendon_slack_length_m: -0.327366
    mt_length_neutral_m: 0.034049
    mt_length_min_m: 0.029382
    mt_length_max_m: 0.044705
    optimal_fibre_length_m: 0.015323
    tendon_slack_length_m: 0.021721
    normalised_length_neutral: 0.8046
  EO4:
    source_optimal_fibre_length_m: 0.258951
    source_tendon_slack_length_m: -0.172314
    mt_length_neutral_m: 0.099076
    mt_length_min_m: 0.06827
    mt_length_max_m: 0.144124
    optimal_fibre_length_m: 0.075853
    tendon_slack_length_m: 0.030344
    normalised_length_neutral: 0.9061
