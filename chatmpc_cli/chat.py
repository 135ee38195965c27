"""``chatmpc chat``: the personalization loop at the terminal.

Reads one line at a time (``chat_input.py``), hands sentences to the session
and slash commands to their handlers (``chat_commands.py``), and prints each
turn at a glance (``chat_text.py``): the marker, θ before → after, the trial
and how its route changed, a small map in the terminal (``preview.py``).  The
pictures are drawn off the interactive path by the session's picture worker;
their paths are shown once.
"""

from __future__ import annotations

from pathlib import Path
from typing import Callable, Iterator

from rich.console import Console

from . import outcome
from . import chat_text
from .chat_commands import SlashCommands
from .chat_input import CTRL_C, PROMPT, ModelLoader
from .history import Change
from .session import Session
from .terminal import shown


class Chat(SlashCommands):
    """Slash commands and sentences for one session, printed to ``console``."""

    def __init__(self, session: Session, console: Console, echo: bool = False,
                 preview: bool = False, loader: ModelLoader | None = None):
        self.session = session
        self.console = console
        self.echo = echo
        self.preview = preview
        self.loader = loader or ModelLoader(session)
        self.since = len(session.history)          # history entries of this session start here
        self._shown_pictures: set[str] = set()
        self._problems = 0
        self._last_ctrl_c = False
        self._lines: Iterator[object] = iter(())   # the reader, for questions back (see confirm)
        self._pushed: list[object] = []            # a line a question back read that was no answer

    # ------------------------------------------------------------------ output

    def say(self, text: str, style: str | None = None) -> None:
        self.console.print(text, style=style, soft_wrap=True, highlight=False)

    def problem(self, text: str) -> None:
        self.console.print(f"[bold red]![/] {shown(text, 400)}", soft_wrap=True, highlight=False)

    def show_trial(self, trial, previous=None) -> None:
        """The trial in a line or two, its outcome, where the pictures are (once), the preview."""
        env = self.session.env
        if previous is None:
            self.say(chat_text.trial_heading(env, trial))
        self.say("  " + chat_text.trial_line(env, trial, previous))
        for line in self.outcome_lines(trial):
            self.say(f"  {line}")
        self.show_pictures(trial)
        self.show_warnings()
        if self.preview:
            self.show_preview()

    def outcome_lines(self, trial) -> list[str]:
        """For each type the last prompt asked about: how its clearance moved, and whether as asked."""
        return self._outcome(trial.outcome)

    def _outcome(self, outcomes) -> list[str]:
        return [shown(line, None) if line.endswith("as asked.") else f"[yellow]{shown(line, None)}[/]"
                for line in outcome.session_lines(self.session, outcomes)]

    def show_pictures(self, trial) -> None:
        from .cli.common import relative

        paths = [Path(p) for p in trial.pictures.values() if p not in self._shown_pictures]
        if paths:
            self._shown_pictures.update(trial.pictures.values())
            folder = relative(paths[0].parent)
            names = ", ".join(shown(p.name) for p in paths)
            self.say(f"  [dim]pictures in {folder}/: {names} (redrawn after each trial)[/]")
        worker = self.session.picture_worker
        problems = worker.problems if worker is not None else []
        for text in problems[self._problems:]:
            self.problem(f"picture not drawn: {text}")
        self._problems = len(problems)

    def show_preview(self) -> None:
        from . import preview
        from .pictures import trial_drawings

        text = preview.render(self.session.env, trial_drawings(self.session.current_trials[-preview.SHOWN_TRIALS:]),
                              width=self.console.width)
        self.console.file.write(text + "\n")
        self.console.file.flush()

    def show_theta(self) -> None:
        s = self.session
        here = "  ".join(f"{shown(t, 40)}={g:.4g}" for t, g in s.gamma.items())
        self.say(f"θ in {shown(s.env.name, 60)}: {here}")
        others = {t: g for t, g in s.theta.items() if t not in s.env.types}
        if others:
            self.say("  other types: " + "  ".join(f"{shown(t, 40)}={g:.4g}" for t, g in others.items()))
        if s.profile_path is not None:
            trials = sum(1 for h in s.history if h.trial is not None)
            self.say(f"  profile: {shown(str(s.profile_path))} ({trials} trials)")

    # ---------------------------------------------------------------- actions

    def trial(self) -> None:
        trials = self.session.current_trials
        previous = trials[-1] if trials else None
        self.show_trial(self.session.run_trial(), previous)

    def show_warnings(self) -> None:
        """Say once, in the turn, what the session could not write (a profile save, pictures)."""
        for warning in self.session.warnings:
            self.say(f"  [yellow]note:[/] {shown(warning, 400)}")
        self.session.warnings.clear()

    def after_change(self, change: Change, always: bool = False) -> None:
        types = self.session.env.types
        self.say(f"  θ {chat_text.format_theta(change.gamma_before, change.gamma_after, types)}")
        for note in change.notes:
            self.say(f"  {shown(note, 400)}")
        here_changed = any(change.gamma_before.get(t) != change.gamma_after[t] for t in types)
        if here_changed or always:
            self.trial()
        else:
            self.say("  θ unchanged here: no new trial", style="dim")
            for line in self._outcome(outcome.without_trial(self.session, change)):
                self.say(f"  {line}")

    def model_ready(self) -> bool:
        """Wait for the sentence model, with a spinner; False (and a message) if it cannot load."""
        if not self.loader.ready:
            with self.console.status("loading the sentence model ...", spinner="dots"):
                self.loader.wait()
        if self.loader.error is not None:
            raise self.loader.error
        return True

    def sentence(self, text: str) -> None:
        from .interpreter import PromptError

        self.model_ready()
        try:
            change = self.session.prompt(text, confirm=self.confirm)
        except PromptError as exc:
            self.problem(f"{exc}; type a sentence, or /help")
            return
        note = f"   [dim]{shown(change.note, 300)}[/]" if change.note else ""
        self.say(f"  marker {chat_text.format_marker(change.marker)}{note}")
        self.after_change(change)

    def confirm(self, question: str) -> bool | None:
        """Ask an unsure reading back ("Keep further from the aquarium? [y/N]"); one line
        from the same reader as the prompts: True on y or yes, False on n, no or an empty
        line, None when the line is no answer (a sentence, a command, Ctrl-C, end of input)."""
        self.say("  " + shown(f"{question} [y/N]", 400))
        try:
            answer = next(self._lines)
        except StopIteration:
            answer = None
        if not isinstance(answer, str):           # Ctrl-C, end of input, a line that is not UTF-8: no
            answer = None
        if self.echo and answer is not None:
            self.say(f"[dim]{PROMPT}[/]{shown(answer, None)}")
        word = (answer or "").strip().lower()
        if answer is not None and word not in ("", "y", "yes", "n", "no"):
            # not an answer but the next sentence (or command): the question is declined
            # and the line is handled as if typed at the prompt, not lost
            self.say("  (not a yes or no: not applied; your line is read as the next prompt)", style="dim")
            self._pushed.append(answer)
            return None
        return None if answer is None else word in ("y", "yes")

    # ------------------------------------------------------------------- loop

    def handle(self, line) -> bool:
        """One line typed; False means leave."""
        if line is CTRL_C:
            if self._last_ctrl_c:
                return False
            self._last_ctrl_c = True
            self.say("[dim](line cleared; Ctrl-C again or Ctrl-D to leave)[/]")
            return True
        self._last_ctrl_c = False
        if line is None:
            self.problem("that line is not UTF-8 text; type it again")
            return True
        text = line.strip()
        if not text:
            return True                                  # an empty line does nothing
        if self.echo:
            self.say(f"[dim]{PROMPT}[/]{shown(line, None)}")
        if text.startswith("/"):
            going_on = self.command(text)
        else:
            self.sentence(text)
            going_on = True
        self.show_warnings()
        return going_on

    def _with_pushed(self, lines: Iterator[object]) -> Iterator[object]:
        """The lines read, each followed by any line a question back gave back (see confirm)."""
        for line in lines:
            yield line
            while self._pushed:
                yield self._pushed.pop(0)

    def run(self, lines, on_interrupt: Callable[[], bool] | None = None) -> str:
        """Read and handle lines until /quit, end of input or Ctrl-C; say how it ended.

        A Ctrl-C during a turn (a trial, the wait for the model) ends that turn; the chat
        goes on when ``on_interrupt()`` says so (on a terminal), else it leaves."""
        self._lines = self._with_pushed(iter(lines))
        while True:
            try:
                for line in self._lines:
                    if not self.handle(line):
                        return "interrupted" if line is CTRL_C else "quit"
                return "end of input"
            except KeyboardInterrupt:
                if on_interrupt is None or not on_interrupt():
                    return "interrupted"
                self._last_ctrl_c = True
                self.say("\n[dim](stopped; Ctrl-C again or Ctrl-D to leave)[/]")
