# learner/language: sources are added to clicker_learner with target_sources(clicker_learner PRIVATE ...).
