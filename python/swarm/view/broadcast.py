"""The newest frame for every page, newest only: a page that reads slowly
skips frames instead of queueing them (nothing here ever waits for a page
but that page's own sender)."""
import asyncio


class Latest:
    def __init__(self):
        self._cond = asyncio.Condition()
        self.seq = 0
        self.payload = None

    async def publish(self, payload):
        async with self._cond:
            self.seq += 1
            self.payload = payload
            self._cond.notify_all()

    async def after(self, seq):
        """(seq, payload) of the first frame newer than `seq`."""
        async with self._cond:
            await self._cond.wait_for(lambda: self.seq != seq)
            return self.seq, self.payload
