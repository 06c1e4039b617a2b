robot: {type: planar_2link, link_lengths: [0.6, 0.6], masses: [0.1, 1e400]}
