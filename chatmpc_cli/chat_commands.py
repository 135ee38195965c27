"""The chat's slash commands: /help, /gamma, /history, /set, /undo, /reset, /env,
/save and /quit.

Each command changes θ through the session (``changes.py``) or shows it, and
prints what happened; a wrong argument is one line of problem, never an end of
the chat.  :class:`SlashCommands` is the part of :class:`chat.Chat` that runs
them; it prints through the chat's ``say`` and ``problem``.
"""

from __future__ import annotations

from rich.markup import escape

from . import chat_text
from .changes import SessionError
from .environment import ConfigError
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
  /history          the trials so far, with their prompts
  /set TYPE=VALUE   set γ directly, VALUE in {BOUNDS_TEXT}  (e.g. /set glass table=0.3, or several: /set vase=0.3 toy=0.2)
  /undo             back to θ before the last prompt or /set (the robot drives again)
  /reset            θ back to its start values (gamma0)
  /env NAME|PATH    switch environment, keeping θ (e.g. /env B)
  /save             write the profile now (it is also saved after every change)
  /quit             leave (so do Ctrl-D and Ctrl-C twice); the profile is kept
Ctrl-C clears the line being typed."""


# the commands that take nothing after them: "/reset vase" or "/undo 3" would do something else than asked
BARE = ("quit", "exit", "q", "help", "h", "?", "gamma", "theta", "history", "undo", "reset", "save")


class SlashCommands:
    """The slash commands of a chat, mixed into Chat; ``command`` runs one."""

    def command(self, line: str) -> bool:
        """Run one slash command; False means leave."""
        name, _, arg = line[1:].strip().partition(" ")
        name, arg = name.lower(), arg.strip()
        s = self.session
        if name in BARE and arg:
            self.problem(f"/{name} takes nothing after it; nothing was done")
            return True
        if name in ("quit", "exit", "q"):
            return False
        if name in ("help", "h", "?"):
            self.say(escape(HELP))
        elif name in ("gamma", "theta"):
            self.show_theta()
        elif name == "history":
            for text in chat_text.history_lines(s, self.since):
                self.say(text)
        elif name == "set":
            self.set(arg)
        elif name == "undo":
            try:
                change = s.undo()
            except SessionError as exc:
                self.problem(str(exc))
                return True
            self.say(f"  {chat_text.undo_text(s.history, change)}")
            self.after_change(change)
        elif name == "reset":
            self.after_change(s.reset())
        elif name == "env":
            self.switch(arg)
        elif name == "save":
            try:
                path = s.save()
            except OSError as exc:
                from .files import reason

                self.problem(f"profile {s.profile_path} not saved ({reason(exc)}); the changes are kept")
                return True
            self.say(f"profile saved: {shown(str(path))}" if path else "no profile to save")
        else:
            self.problem(f"unknown command /{name}; type /help for the commands")
        return True

    def set(self, arg: str) -> None:
        from .theta import SEVERAL, assignments

        if "=" not in arg:
            self.problem(f"usage: /set TYPE=VALUE, for example /set vase=0.3; {SEVERAL}")
            return
        try:
            pairs = assignments(arg, self.session.env.types)
        except ValueError as exc:
            self.problem(f"/set: {exc}")
            return
        try:
            change = self.session.set_gammas(pairs)
        except SessionError as exc:
            self.problem(str(exc))
            return
        self.after_change(change)

    def switch(self, arg: str) -> None:
        from .environment_file import shipped_environments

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
        self.say(f"now in environment [bold]{shown(s.env.name, 60)}[/]  ({shown(s.env.source)})")
        for note in change.notes:
            self.say(f"  {shown(note, 400)}")
        trials = s.current_trials
        if trials and trials[-1].gamma == s.gamma:
            self.say(f"  θ unchanged since Trial {trials[-1].number} here: no new trial", style="dim")
            return
        self.say(f"  θ {chat_text.format_theta(change.gamma_before, change.gamma_after, s.env.types)}")
        self.trial()
