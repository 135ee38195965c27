"""``chatmpc chat``: the personalization loop at the terminal.

Reads one line at a time (with line editing and history when standard input
is a terminal, plain lines otherwise), hands sentences to the session and
slash commands to their handlers, and prints what happened with rich.
"""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Callable, Iterator

from rich.console import Console
from rich.markup import escape

from . import outcome
from .environment import ConfigError
from .session import Change, Session, SessionError
from .terminal import shown
from .theta import BOUNDS_TEXT

HELP = f"""\
Type a sentence about how the robot should treat an obstacle type, for example
  Separate from the vase.      You don't have to be so careful about the toy.
Each sentence updates θ (one barrier rate γ per obstacle type; smaller is more
careful) and, when θ changed, the robot drives again and the pictures are redrawn.

Commands:
  /help             this text
  /gamma            show θ
  /set TYPE=VALUE   set one γ directly, VALUE in {BOUNDS_TEXT}  (e.g. /set glass table=0.3)
  /undo             back to θ before the last change
  /reset            θ back to its start values (gamma0)
  /env NAME|PATH    switch environment, keeping θ (e.g. /env B)
  /save             write the profile now (it is also saved after every change)
  /quit             leave (so do Ctrl-D and Ctrl-C); the profile is kept"""

PROMPT = "chatmpc> "


def _arrow(before: float | None, after: float) -> str:
    if before is None:
        return f"{after:.4g} (new)"
    if abs(before - after) <= 1e-12 * max(1.0, abs(after)):
        return f"{after:.4g}"
    return f"{before:.4g} → [bold]{after:.4g}[/]"


def format_marker(marker) -> str:
    sign = {-1: "−1", 0: "0", 1: "+1"}
    return "  ".join(f"{escape(t)} {sign.get(int(s), s)}" for t, s in marker.items())


def format_theta(change: Change, types) -> str:
    return "  ".join(f"{escape(t)} {_arrow(change.gamma_before.get(t), change.gamma_after[t])}" for t in types)


def line_reader(history_file: Path | None, stdin=None) -> Iterator[str | None]:
    """Lines typed by the user (None for a line that is not UTF-8); ends at end of
    input.  Ctrl-C raises KeyboardInterrupt."""
    stdin = stdin or sys.stdin
    if stdin.isatty() and sys.stdout.isatty():
        try:
            from prompt_toolkit import PromptSession
            from prompt_toolkit.history import FileHistory, InMemoryHistory
        except ImportError:  # pragma: no cover - prompt_toolkit is a dependency
            pass
        else:
            history = InMemoryHistory()
            if history_file is not None:
                try:
                    history_file.parent.mkdir(parents=True, exist_ok=True)
                    history_file.touch()
                    history = FileHistory(str(history_file))
                except OSError:
                    pass
            prompt_session = PromptSession(history=history)
            while True:
                try:
                    yield prompt_session.prompt(PROMPT)
                except EOFError:
                    return
    raw = getattr(stdin, "buffer", None)
    while True:
        if raw is None:
            line = stdin.readline()
            if not line:
                return
        else:
            data = raw.readline()
            if not data:
                return
            try:
                line = data.decode("utf-8")
            except UnicodeDecodeError:
                yield None
                continue
        yield line.rstrip("\r\n")


class Chat:
    """Slash commands and sentences for one session, printed to ``console``."""

    def __init__(
        self,
        session: Session,
        console: Console,
        echo: bool = False,
        table: Callable | None = None,
    ):
        self.session = session
        self.console = console
        self.echo = echo
        self.table = table
        self._lines: Iterator[str | None] = iter(())   # the reader, for questions back (see confirm)

    # ------------------------------------------------------------------ output

    def say(self, text: str, style: str | None = None) -> None:
        self.console.print(text, style=style, soft_wrap=True)

    def problem(self, text: str) -> None:
        self.console.print(f"[bold red]![/] {escape(text)}", soft_wrap=True)

    def show_trial(self, trial) -> None:
        env = self.session.env
        title = f"Trial {trial.number} in {env.name}"
        if trial.prompt:
            title += f": “{trial.prompt}”"
        elif trial.note and trial.number > 1:
            title += f" ({trial.note})"
        if self.table is not None:
            self.console.print(self.table(env, trial.episode, title=escape(title)))
        self.show_outcome(trial.outcome)
        for kind, path in trial.pictures.items():
            self.say(f"  {kind:9s} {escape(path)}")

    def show_outcome(self, outcomes) -> None:
        for line in outcome.session_lines(self.session, outcomes):
            self.say(f"  {shown(line, None)}", style=None if line.endswith("as asked.") else "yellow")

    def show_theta(self) -> None:
        s = self.session
        here = "  ".join(f"{escape(t)}={g:.4g}" for t, g in s.gamma.items())
        self.say(f"θ in {escape(s.env.name)}: {here}")
        others = {t: g for t, g in s.theta.items() if t not in s.env.types}
        if others:
            self.say("  other types: " + "  ".join(f"{escape(t)}={g:.4g}" for t, g in others.items()))
        if s.profile_path is not None:
            trials = sum(1 for h in s.history if h.trial is not None)
            self.say(f"  profile: {escape(str(s.profile_path))} ({trials} trials)")

    # ---------------------------------------------------------------- actions

    def trial(self) -> None:
        self.show_trial(self.session.run_trial())

    def after_change(self, change: Change, always: bool = False) -> None:
        types = self.session.env.types
        self.say(f"  θ: {format_theta(change, types)}")
        for note in change.notes:
            self.say(f"  {escape(note)}")
        here_changed = any(change.gamma_before.get(t) != change.gamma_after[t] for t in types)
        if here_changed or always:
            self.trial()
        else:
            self.say("  θ unchanged here: no new trial", style="dim")
            self.show_outcome(outcome.without_trial(self.session, change))

    def sentence(self, text: str) -> None:
        from .interpreter import PromptError

        try:
            change = self.session.prompt(text, confirm=self.confirm)
        except PromptError as exc:
            self.problem(f"{exc}; type a sentence, or /help")
            return
        self.say(f"  marker: {format_marker(change.marker)}")
        if change.note:
            self.say(f"  {escape(change.note)}", style="dim")
        self.after_change(change)

    def confirm(self, question: str) -> bool:
        """Ask an unsure reading back ("Keep further from the aquarium? [y/N]"); one line
        from the same reader as the prompts, yes only on y or yes."""
        self.say("  " + escape(f"{question} [y/N]"))
        try:
            answer = next(self._lines)
        except StopIteration:
            answer = None
        if self.echo and answer is not None:
            self.say(f"[dim]{PROMPT}[/]{escape(answer)}")
        return (answer or "").strip().lower() in ("y", "yes")

    def command(self, line: str) -> bool:
        """Run one slash command; False means leave."""
        name, _, arg = line[1:].strip().partition(" ")
        name, arg = name.lower(), arg.strip()
        s = self.session
        if name in ("quit", "exit", "q"):
            return False
        if name in ("help", "h", "?"):
            self.say(escape(HELP))
        elif name in ("gamma", "theta"):
            self.show_theta()
        elif name == "set":
            self.set(arg)
        elif name == "undo":
            try:
                change = s.undo()
            except SessionError as exc:
                self.problem(str(exc))
                return True
            self.say(f"  {escape(change.note)}")
            self.after_change(change)
        elif name == "reset":
            self.after_change(s.reset())
        elif name == "env":
            self.switch(arg)
        elif name == "save":
            path = s.save()
            self.say(f"profile saved: {escape(str(path))}" if path else "no profile to save")
        else:
            self.problem(f"unknown command /{name}; type /help for the commands")
        return True

    def set(self, arg: str) -> None:
        from .theta import parse_number, split_assignment

        try:
            type_name, number = split_assignment(arg)
        except ValueError:
            self.problem("usage: /set TYPE=VALUE, for example /set vase=0.3")
            return
        try:
            value = parse_number(number)
        except ValueError as exc:
            self.problem(f"/set: {exc}")
            return
        try:
            change = self.session.set_gamma(type_name, value)
        except SessionError as exc:
            self.problem(str(exc))
            return
        self.after_change(change)

    def switch(self, arg: str) -> None:
        from .environment import shipped_environments

        s = self.session
        if not arg:
            names = ", ".join(shipped_environments())
            self.problem(f"usage: /env NAME or /env PATH (now in {s.env.name}; shipped: {names})")
            return
        try:
            change = s.switch(arg)
        except ConfigError as exc:
            self.problem(f"{exc}; staying in environment {s.env.name}")
            return
        self.say(f"now in environment [bold]{escape(s.env.name)}[/]  ({escape(s.env.source)})")
        for note in change.notes:
            self.say(f"  {escape(note)}")
        trials = s.current_trials
        if trials and trials[-1].gamma == s.gamma:
            self.say(f"  θ unchanged since Trial {trials[-1].number} here: no new trial", style="dim")
            return
        self.say(f"  θ: {format_theta(change, s.env.types)}")
        self.trial()

    # ------------------------------------------------------------------- loop

    def handle(self, line: str | None) -> bool:
        if line is None:
            self.problem("that line is not UTF-8 text; type it again")
            return True
        if self.echo:
            self.say(f"[dim]{PROMPT}[/]{escape(line)}")
        text = line.strip()
        if not text:
            self.problem("empty prompt: type a sentence about an obstacle, or /help")
            return True
        if text.startswith("/"):
            return self.command(text)
        self.sentence(text)
        return True

    def run(self, lines) -> str:
        """Read and handle lines until /quit, end of input or Ctrl-C; say how it ended."""
        self._lines = iter(lines)
        try:
            for line in self._lines:
                if not self.handle(line):
                    return "quit"
        except KeyboardInterrupt:
            return "interrupted"
        return "end of input"
