"""Stage 3: a run's summary (:mod:`.summary`), its checks against the objectives
(:mod:`.objectives`), chain fatigue (:mod:`.fatigue`) and the evaluated run (:mod:`.run`). No Qt."""
