"""ChatMPC: natural-language personalization of an MPC-CBF controller.

The package is the paper's Fig. 2, two loops, each block a module::

    control loop (every time step)              personalization loop (once per prompt)

      plant.py  P: x(k+1) = A x(k) + B u(k)       users.py        H: a simulated user (studies)
         ^                  |                        |  a sentence
         | u(k)             | x(k)                   v
      controller.py  C_theta: MPC-CBF by SCP      interpreter/    A = f_up o f_int
        prediction.py   S_x, S_u and the cost        text, mentions, clauses, polarity, words, idioms:
        subproblem*.py  the convexified problem        what the sentence says of which type
                        (Clarabel direct, cvxpy)     embedding, classifier, token_head: away /
        plan.py         barrier residuals              closer / none per clause (extractor.py)
        refinement.py,  Newton on the KKT            updater.py: theta <- f_up(theta, marker)
        newton.py       conditions                      |  theta
      episode.py  run_episode(env, gamma) --------> session.py: theta, trials, history
                  -> Episode (a trial's run)          changes.py (prompt, /set, /undo, /reset,
                                                      /env), outcome.py (did it move as asked?)

Around them: ``environment.py`` / ``environment_file.py`` (rooms, validated field by field),
``theta.py`` (gamma's bounds, one source for every part), ``profile.py`` and ``history.py``
(theta kept between sessions), ``pictures.py`` / ``render*.py`` (drawn off the interactive
path), ``study.py`` / ``study_dask.py`` (many simulated users, in-process or on Dask), and the
thin terminal front ends ``cli/``, ``chat.py`` and ``replay.py``.  The library prints nothing;
the front ends show what it returns.
"""

__version__ = "0.1.0"
