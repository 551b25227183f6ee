  # A passive ankle exoskeleton (examples/plugin, AnkleExoSpring): a linear
  # rotational spring on each ankle, M = -k (theta - theta0) on the
  # dorsiflexion angle theta; k [N m/rad], theta0 [deg].
  - {type: AnkleExoSpring, sides: [r, l], stiffness: 80, rest_angle_deg: 5}
