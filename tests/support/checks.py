"""One line per check, then "N passed, M failed" (the line ctest and CI read), for test scripts.

    checks = Checks()
    checks.check(ok, "what was checked")
    return checks.finish()   # prints the totals, 1 on any failure, else 0"""


class Checks:
    def __init__(self):
        self.count, self.failed = 0, 0

    def check(self, ok, text):
        self.count += 1
        self.failed += not ok
        print(f"{'ok  ' if ok else 'FAIL'} {text}")
        return ok

    def finish(self):
        print(f"{self.count - self.failed} passed, {self.failed} failed")
        return 1 if self.failed else 0
