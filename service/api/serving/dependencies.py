"""FastAPI dependencies shared by the routes."""

from typing import Annotated

from fastapi import Depends, Request

from service.settings import Settings


def settings_of(request: Request) -> Settings:
    """The settings the running app was built with (see service.app.create_app)."""
    settings: Settings = request.app.state.settings
    return settings


async def get_settings(request: Request) -> Settings:
    # async: FastAPI runs a plain-def dependency in its thread pool, a costly hop for this.
    return settings_of(request)


SettingsDep = Annotated[Settings, Depends(get_settings)]
