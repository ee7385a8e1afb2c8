//! A session's run: started, handed the edits, and its boards stepped round by round.

use crate::colony::{Colony, StepStats};
use crate::error::Error;
use crate::grid::metrics::RECOVERY_FACTOR;
use crate::session::report::{BoardStats, IterationRow};
use crate::session::state::{EditRecord, RunLog, Session};

impl Session {
    /// A fresh run on the current state: one exact search, then every board's colony
    /// seeded from it, iteration 0.
    pub fn reset(&mut self) -> Result<(), Error> {
        let (s, g) = self.endpoints()?;
        self.drop_run();
        let jps = self.jps()?;
        // Every board plans on the session's robot map (the boards share the map-related
        // parameters, radius included): no colony closes the cells again.
        let mut colonies = Vec::new();
        for v in self.board_variants() {
            let open = self.planning_grid().clone();
            colonies.push(Colony::on_open(open, s, g, v.params, jps.clone())?);
        }
        self.colonies = colonies;
        self.taken = self.grid.clone();
        self.log = Some(RunLog {
            start_link: self.to_link(),
            optimal: jps.length,
            rows: Vec::new(),
        });
        self.edited = false;
        Ok(())
    }

    /// Hands a change of map or endpoints to a run now instead of at its next step: one
    /// exact search, then every colony takes the changed map (`Colony::edit`), and the
    /// change is recorded (`edits`). Returns the record, or `None` when no run is on or
    /// nothing changed. If the change leaves the goal unreachable it is refused and the
    /// run waits, whole, for an edit that joins them again.
    pub fn apply_edits(&mut self) -> Result<Option<&EditRecord>, Error> {
        if self.colonies.is_empty() || !self.edited {
            return Ok(None);
        }
        let (s, g) = self.endpoints()?;
        let jps = self.jps()?;
        if !jps.found {
            return Err(Error::Unreachable { start: s, goal: g });
        }
        // The map as painted that the colonies last took (they keep the robot's own).
        let old = &self.taken;
        let changed = |now_free: bool| -> Vec<u32> {
            (0..self.grid.len() as u32)
                .filter(|&i| old.free_index(i) != now_free && self.grid.free_index(i) == now_free)
                .collect()
        };
        let record = EditRecord {
            iteration: self.iteration(),
            optimal: jps.length,
            recovery: vec![None; self.colonies.len()],
            freed: changed(true),
            blocked: changed(false),
            costs: (0..self.grid.len() as u32)
                .filter(|&i| {
                    let was = if old.free_index(i) { old.cost(i) } else { 1 };
                    self.grid.free_index(i) && self.grid.cost(i) != was
                })
                .map(|i| (i, self.grid.cost(i)))
                .collect(),
            ends: (self.start, self.goal),
        };
        let open = self.planning_grid().clone();
        for c in &mut self.colonies {
            c.edit_open(open.clone(), s, g, jps.clone())?;
        }
        self.taken = self.grid.clone();
        // The colonies dropped the ants under way: they walked the old map.
        self.round_ms.clear();
        self.edited = false;
        self.edits.push(record);
        Ok(self.edits.last())
    }

    /// One iteration of every board, in board order (a run starts if none is on). After
    /// painting or moving an endpoint, the run goes on on the changed map
    /// ([`Session::apply_edits`]); if the change leaves the goal unreachable the step is
    /// refused and the run waits, whole. After a new map or new parameters the run starts
    /// from iteration 1.
    pub fn step_boards(&mut self) -> Result<Vec<StepStats>, Error> {
        let timed = self.step_boards_timed(|| 0.0)?;
        Ok(timed.into_iter().map(|(st, _)| st).collect())
    }

    /// As [`Session::step_boards`], with the time each board's iteration took on `clock`
    /// (milliseconds; the core has no clock of its own, as wasm has none without the host).
    pub fn step_boards_timed(
        &mut self,
        clock: impl FnMut() -> f64,
    ) -> Result<Vec<(StepStats, f64)>, Error> {
        Ok(self
            .step_boards_until(clock, f64::INFINITY)?
            .expect("a round without a deadline ends"))
    }

    /// One round of [`Session::step_boards_timed`], walked until `clock` reaches
    /// `deadline`: every board's ants walk on (at least one ant per board per call), and
    /// when the last board's last ant has walked, every board ends its iteration and the
    /// stats come back, with the time each board spent over all the calls. Until then
    /// `None`, and nothing of the run has changed: a page spreads a big map's iteration over
    /// frames this way and stays responsive, with the same run as whole steps give. An edit
    /// is taken at the start of a round; an edit applied now ([`Session::apply_edits`]), a
    /// reset or new parameters drop the round under way.
    pub fn step_boards_until(
        &mut self,
        mut clock: impl FnMut() -> f64,
        deadline: f64,
    ) -> Result<Option<Vec<(StepStats, f64)>>, Error> {
        if self.colonies.is_empty() {
            self.reset()?;
        }
        if self.round_ms.is_empty() {
            self.apply_edits()?;
            self.round_ms = vec![0.0; self.colonies.len()];
        }
        let mut walked = true;
        for (c, ms) in self.colonies.iter_mut().zip(&mut self.round_ms) {
            if c.ants_walked() == c.params().ants {
                continue;
            }
            let t0 = clock();
            walked &= c.walk_until(|| clock() >= deadline);
            *ms += clock() - t0;
        }
        if !walked {
            return Ok(None);
        }
        let out: Vec<(StepStats, f64)> = self
            .colonies
            .iter_mut()
            .zip(std::mem::take(&mut self.round_ms))
            .map(|(c, ms)| {
                let t0 = clock();
                let st = c.finish_walk();
                (st, ms + clock() - t0)
            })
            .collect();
        self.record_round(&out);
        Ok(Some(out))
    }

    /// Whether a round is under way: some ants of the next iteration have walked
    /// ([`Session::step_boards_until`]) and the iteration has not ended.
    pub fn round_under_way(&self) -> bool {
        !self.round_ms.is_empty()
    }

    /// The bookkeeping of a round that ended: the last stats, the run log's row, and the
    /// recovery of each board after the last edit.
    fn record_round(&mut self, out: &[(StepStats, f64)]) {
        self.last = out.iter().map(|(st, _)| st.clone()).collect();
        if let Some(log) = &mut self.log {
            if log.rows.len() < self.params.iterations as usize {
                log.rows.push(IterationRow {
                    iteration: out[0].0.iteration,
                    boards: out.iter().map(|(st, _)| BoardStats::from(st)).collect(),
                });
            }
        }
        if let Some(last) = self.edits.last_mut() {
            for (rec, (st, _)) in last.recovery.iter_mut().zip(out) {
                let back = st
                    .best
                    .is_some_and(|b| b.length <= last.optimal * RECOVERY_FACTOR);
                if rec.is_none() && back {
                    *rec = Some(st.iteration - last.iteration);
                }
            }
        }
    }

    /// One iteration of every board; the stats of the last (see [`Session::colony`]).
    pub fn step(&mut self) -> Result<StepStats, Error> {
        Ok(self
            .step_boards()?
            .pop()
            .expect("a session has at least one board"))
    }

    /// `n` iterations (at least one); the stats of the last board's last.
    pub fn step_many(&mut self, n: u32) -> Result<StepStats, Error> {
        let mut last = self.step()?;
        for _ in 1..n {
            last = self.step()?;
        }
        Ok(last)
    }
}

#[cfg(test)]
mod tests {
    use crate::colony::params::Params;
    use crate::colony::Colony;
    use crate::grid::metrics::RECOVERY_FACTOR;
    use crate::session::{Boards, Session};

    #[test]
    fn painting_refuses_endpoints_and_keeps_runs_going() {
        let mut p = Session::new(10, 10).unwrap();
        assert_eq!(p.start(), (0, 0));
        assert_eq!(p.goal(), (9, 9));
        assert!(!p.set_cell(0, 0, true).unwrap());
        assert!(p.set_cell(5, 5, true).unwrap());
        assert!(!p.set_cell(5, 5, true).unwrap());
        assert!(p.set_cell(10, 0, true).is_err());
        p.step().unwrap();
        p.step().unwrap();
        assert_eq!(p.colony().unwrap().iteration(), 2);
        p.set_cell(6, 6, true).unwrap();
        let st = p.step().unwrap();
        assert_eq!(st.iteration, 3, "the run goes on on the changed map");
        assert_eq!(
            p.colony().unwrap().pheromone_f64()[p.grid().index(6, 6) as usize],
            0.0
        );
        // New parameters start a new run.
        p.set_params(Params {
            ants: 7,
            ..Params::default()
        })
        .unwrap();
        assert_eq!(p.step().unwrap().iteration, 1);
    }

    /// Ending a run drops what the views show (pheromone, paths, edits), keeps the map,
    /// and the next step starts a fresh run on it.
    #[test]
    fn an_ended_run_leaves_the_map_alone() {
        let mut p = Session::comparison(10, 10).unwrap();
        p.step_many(5).unwrap();
        p.set_cell(5, 5, true).unwrap();
        p.apply_edits().unwrap();
        assert!(p.colony().is_some() && !p.edits().is_empty());
        p.set_cell(4, 4, true).unwrap();
        p.end_run();
        assert!(p.colony().is_none() && p.edits().is_empty() && p.last_stats().is_empty());
        assert!(
            !p.grid().free(4, 4) && !p.grid().free(5, 5),
            "the map stays"
        );
        let st = p.step().unwrap();
        assert_eq!(st.iteration, 1, "a fresh run");
        let best = p.colony().unwrap().best_path();
        assert!(best.iter().all(|&i| p.grid().free_index(i)));
    }

    /// A map with a wall of random gaps, for the session tests.
    fn comparison_on_noise() -> Session {
        let g = crate::grid::generate::random_obstacles(30, 30, 0.2, 7).unwrap();
        let mut p = Session::comparison(30, 30).unwrap();
        p.load_connected(g);
        p.set_params(Params {
            ants: 12,
            iterations: 60,
            ..Params::default()
        })
        .unwrap();
        p
    }

    #[test]
    fn a_comparison_runs_the_classic_colony_and_jpiaco_as_lone_colonies_would() {
        let mut p = comparison_on_noise();
        assert_eq!(p.boards().names(), ["aco", "jpiaco"]);
        let (s, g) = p.endpoints().unwrap();
        let mut lone: Vec<Colony> = p
            .board_variants()
            .into_iter()
            .map(|v| Colony::new(p.grid().clone(), s, g, v.params).unwrap())
            .collect();
        for _ in 0..15 {
            let both = p.step_boards().unwrap();
            assert_eq!(both.len(), 2);
            for (st, c) in both.iter().zip(&mut lone) {
                assert_eq!(st, &c.step(), "board and lone colony differ");
            }
        }
        let [aco, jp] = p.colonies() else {
            panic!("two boards")
        };
        assert!(aco.params().is_classic());
        assert_eq!(jp.params(), p.params());
        assert_eq!(aco.jps().length, jp.jps().length, "one search for both");
        // Switching one improvement off changes JPIACO only; the classic board stays classic.
        p.set_params(Params {
            turn_heuristic: false,
            ..p.params().clone()
        })
        .unwrap();
        assert!(p.colonies().is_empty(), "new parameters drop the run");
        p.step_boards().unwrap();
        assert!(p.colonies()[0].params().is_classic());
        assert!(!p.colonies()[1].params().turn_heuristic);
        assert!(p.board_index("jpiaco").unwrap() == 1);
        let e = p.board_index("pso").unwrap_err();
        assert_eq!(e.field(), Some("board"));
        assert!(e.to_string().contains("aco, jpiaco"), "{e}");
    }

    /// A variants session runs one board per preset, in preset order, each as a lone
    /// colony with that preset's parameters would.
    #[test]
    fn presets_side_by_side_run_as_lone_colonies_would() {
        let mut p = comparison_on_noise();
        p.set_boards(Boards::presets(&["oracle", "classic", "paper"]).unwrap());
        assert_eq!(p.boards().names(), ["classic", "paper", "oracle"]);
        let (s, g) = p.endpoints().unwrap();
        let mut lone: Vec<Colony> = ["classic", "paper", "oracle"]
            .iter()
            .map(|n| {
                let params = crate::colony::preset(n, p.params()).unwrap();
                Colony::new(p.grid().clone(), s, g, params).unwrap()
            })
            .collect();
        for _ in 0..8 {
            for (st, c) in p.step_boards().unwrap().iter().zip(&mut lone) {
                assert_eq!(st, &c.step());
            }
        }
        // The custom variant is the session's parameters as set, after the presets.
        p.set_params(Params {
            jps_seed: false,
            ..p.params().clone()
        })
        .unwrap();
        p.set_boards(Boards::presets(&["custom", "jpiaco"]).unwrap());
        assert_eq!(p.boards().names(), ["jpiaco", "custom"]);
        let v = p.board_variants();
        assert!(v[0].params.jps_seed && !v[1].params.jps_seed);
        assert_eq!(&v[1].params, p.params());
        let e = Boards::presets(&["classic", "pso"]).unwrap_err();
        assert_eq!(e.field(), Some("boards"));
        assert!(
            e.to_string().contains("classic, paper, jpiaco, oracle"),
            "{e}"
        );
    }

    /// Rounds walked against a deadline (a clock that runs out after every few ants) give
    /// the run that whole steps give, row for row; an edit between rounds is taken at the
    /// next round's start, and an edit applied in the middle of a round drops it.
    #[test]
    fn rounds_walked_in_parts_are_the_rounds_of_whole_steps() {
        let mut whole = comparison_on_noise();
        let mut parts = comparison_on_noise();
        let mut t = 0.0;
        let mut calls = 0;
        for k in 1..=10u32 {
            let a = whole.step_boards().unwrap();
            // Each call of the clock is one ms; a deadline 5 ms on stops after a few ants.
            let b = loop {
                calls += 1;
                let deadline = t + 5.0;
                let mut clock = || {
                    t += 1.0;
                    t
                };
                if let Some(b) = parts.step_boards_until(&mut clock, deadline).unwrap() {
                    break b;
                }
                assert_eq!(
                    parts.iteration(),
                    k - 1,
                    "nothing moves before the round ends"
                );
            };
            let a: Vec<_> = a.into_iter().collect();
            let b: Vec<_> = b.into_iter().map(|(st, _)| st).collect();
            assert_eq!(a, b, "round {k}");
        }
        assert!(calls > 20, "the rounds were cut ({calls} calls)");
        // A round under way, then an edit applied now: the round is dropped, and both runs go
        // on alike on the new map.
        assert!(parts.step_boards_until(|| 1.0, 0.0).unwrap().is_none());
        for p in [&mut whole, &mut parts] {
            p.set_cell(15, 3, !p.grid().free(15, 3)).ok();
            p.apply_edits().unwrap();
        }
        assert_eq!(
            whole.step_boards().unwrap(),
            parts.step_boards().unwrap(),
            "the round under way was dropped"
        );
        assert_eq!(whole.run_report().unwrap(), parts.run_report().unwrap());
    }

    #[test]
    fn an_edit_during_a_comparison_keeps_both_runs_going_on_the_new_map() {
        let mut p = comparison_on_noise();
        for _ in 0..20 {
            p.step_boards().unwrap();
        }
        let before = p.colony().unwrap().jps().length;
        // A wall across the JPIACO best path (start and goal are never blocked).
        let best = p.colony().unwrap().best_path().to_vec();
        let mid = p.grid().coords(best[best.len() / 2]);
        p.paint_line(mid.0, 0, mid.0, 29, true).unwrap();
        p.set_cell(mid.0, 0, false).unwrap();
        let rec = p
            .apply_edits()
            .unwrap()
            .expect("a run took the edit")
            .clone();
        assert_eq!(rec.iteration, 20);
        assert!(rec.optimal > before, "{} vs {before}", rec.optimal);
        assert_eq!(rec.recovery, [None, None]);
        assert!(p.apply_edits().unwrap().is_none(), "nothing new to apply");
        for c in p.colonies() {
            assert_eq!(c.jps().length, rec.optimal);
            assert!(c.best_path().is_empty(), "the best crossed the new wall");
        }
        for _ in 0..40 {
            let both = p.step_boards().unwrap();
            assert!(both.iter().all(|st| st.iteration > 20));
            let grid = p.grid();
            for c in p.colonies() {
                for y in 1..30 {
                    let i = grid.index(mid.0, y) as usize;
                    assert_eq!(c.pheromone_f64()[i], 0.0);
                }
                assert!(c.ant_cells().iter().all(|&i| grid.free_index(i)));
                assert!(c.best_path().iter().all(|&i| grid.free_index(i)));
            }
        }
        assert_eq!(p.iteration(), 60);
        let rec = &p.edits()[0];
        let jp = rec.recovery[1].expect("JPIACO is back within 1% of the new optimum");
        assert!((1..=40).contains(&jp), "{jp}");
        assert!(
            p.colony().unwrap().best_metrics().unwrap().length <= rec.optimal * RECOVERY_FACTOR
        );
    }

    #[test]
    fn an_edit_that_cuts_the_goal_off_pauses_the_run_and_loses_nothing() {
        let mut p = Session::new(12, 12).unwrap();
        p.step_many(4).unwrap();
        let best = p.colony().unwrap().best_path().to_vec();
        p.paint_line(6, 0, 6, 11, true).unwrap();
        let e = p.step().unwrap_err();
        assert_eq!(e.kind(), "unreachable", "{e}");
        assert_eq!(
            p.colony().unwrap().iteration(),
            4,
            "nothing ran, nothing was lost"
        );
        assert_eq!(p.colony().unwrap().best_path(), &best[..]);
        // Undo part of the wall: the run goes on from iteration 5.
        p.set_cell(6, 11, false).unwrap();
        assert_eq!(p.step().unwrap().iteration, 5);
    }

    #[test]
    fn unreachable_goal_is_reported() {
        let mut p = Session::new(5, 5).unwrap();
        p.paint_line(0, 2, 4, 2, true).unwrap();
        let e = p.step().unwrap_err();
        assert!(e.to_string().contains("unreachable"), "{e}");
        assert!(!p.jps().unwrap().found);
    }
}
