"""FastAPI dependencies shared by the routes."""

from typing import Annotated

from fastapi import Depends, Request

from service.settings import Settings


def get_settings(request: Request) -> Settings:
    """The settings the running app was built with (see service.app.create_app)."""
    settings: Settings = request.app.state.settings
    return settings


SettingsDep = Annotated[Settings, Depends(get_settings)]
